// The library as a user sees it: only include/meshspline/ headers (and tests/support/, which
// uses only those) are on this test's include path. Builds, checks, writes and reads back
// results of the mesh methods.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "meshspline/biquartic.hpp"
#include "meshspline/continuity.hpp"
#include "meshspline/coons.hpp"
#include "meshspline/error.hpp"
#include "meshspline/mesh_normals.hpp"
#include "meshspline/mesh_soup.hpp"
#include "meshspline/result_io.hpp"
#include "meshspline/shape.hpp"
#include "meshspline/subdivision_curvature_samples.hpp"
#include "support/corpus.hpp"

namespace meshspline {
namespace {

std::filesystem::path scratch_folder(const std::string& name) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / "meshspline_api" / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

Eigen::Vector3d corner_point(const BSplineSurface& s, int corner) {
  const double u = corner == 1 || corner == 2 ? s.u_end() : s.u_start();
  const double v = corner >= 2 ? s.v_end() : s.v_start();
  return s.evaluate(u, v);
}

// Every patch corner that carries a mesh vertex lies on it: evaluated directly, not by the checker.
double max_corner_distance(const PatchSet& set, const PolyMesh& mesh) {
  double worst = 0;
  for (const Patch& p : set.patches)
    for (int k = 0; k < 4; ++k)
      if (p.corners[k].valid())
        worst = std::max(worst, (corner_point(p.surface, k) - mesh.position(p.corners[k])).norm());
  return worst;
}

void expect_same_patches(const PatchSet& a, const PatchSet& b) {
  EXPECT_EQ(a.method, b.method);
  ASSERT_EQ(a.patches.size(), b.patches.size());
  for (std::size_t i = 0; i < a.patches.size(); ++i) {
    const BSplineSurface& s = a.patches[i].surface;
    const BSplineSurface& t = b.patches[i].surface;
    EXPECT_EQ(s.knots_u(), t.knots_u()) << "patch " << i;
    EXPECT_EQ(s.knots_v(), t.knots_v()) << "patch " << i;
    EXPECT_EQ(s.control_points(), t.control_points()) << "patch " << i;
    EXPECT_EQ(a.patches[i].corners, b.patches[i].corners) << "patch " << i;
  }
}

TEST(PublicApi, G2CoonsOnTheCubeInterpolatesAndIsG2) {
  const PolygonSoup soup = test::corpus_soup("generated/cube.obj");
  const PolyMesh mesh(soup);
  const CoonsSurface surface = build_coons_surface(soup);
  EXPECT_EQ(surface.quads, 6u);
  ASSERT_EQ(surface.patches.patches.size(), 6u);
  EXPECT_EQ(surface.patches.method, "g2");
  EXPECT_LE(max_corner_distance(surface.patches, mesh), 1e-14);

  const ContinuityReport report = test::check_against_mesh(surface.patches, mesh);
  EXPECT_EQ(report.boundaries.size(), 12u);
  EXPECT_TRUE(report.unmatched.empty());
  ASSERT_TRUE(report.interpolation.has_value());
  EXPECT_LE(report.interpolation->position_max, 1e-12);
  EXPECT_LE(report.interpolation->normal_max, 1e-8);
  EXPECT_LE(report.maxima.g0.value, 1e-10);
  EXPECT_LE(report.maxima.g1.value, 1e-8);
  EXPECT_LE(report.maxima.g2_rel.value, 1e-6);
  EXPECT_LE(report.maxima.vertex_g2_rel.value, 1e-6);

  // The PolyMesh entry point builds the same surface.
  expect_same_patches(build_coons_surface(mesh).patches, surface.patches);
}

TEST(PublicApi, G1CoonsWithClassicTangentsOnAQuadrangulatedMesh) {
  const PolygonSoup soup = test::corpus_soup("generated/cutcube.obj");  // pentagons and a triangle
  const PolyMesh mesh(soup);
  const CoonsSurface surface =
      build_coons_surface(soup, {CoonsContinuity::kG1, CoonsTangents::kClassic});
  EXPECT_EQ(surface.patches.method, "g1");
  EXPECT_GT(surface.quads, mesh.num_faces());
  EXPECT_EQ(surface.patches.patches.size(), surface.quads);
  const ContinuityReport report = test::check_against_mesh(surface.patches, mesh);
  EXPECT_TRUE(report.unmatched.empty());
  EXPECT_LE(report.interpolation->position_max, 1e-12);
  EXPECT_LE(report.maxima.g1.value, 1e-8);
  EXPECT_LE(report.maxima.vertex_g1.value, 1e-8);
}

TEST(PublicApi, BiquarticAndBicubicOnTheCube) {
  const PolyMesh mesh(test::corpus_soup("generated/cube.obj"));
  const BiquarticSurface biquartic = build_biquartic_surface(mesh);
  EXPECT_EQ(biquartic.patches.method, "biquartic");
  EXPECT_LE(biquartic.max_g1_residual, 1e-10);
  EXPECT_LE(max_corner_distance(biquartic.patches, mesh), 1e-14);
  const ContinuityReport report = test::check_against_mesh(biquartic.patches, mesh);
  EXPECT_LE(report.interpolation->normal_max, 1e-8);
  EXPECT_LE(report.maxima.g1.value, 1e-8);

  const BiquarticSurface bicubic =
      build_biquartic_surface(mesh, BiquarticOptions{BiquarticKind::kBicubic});
  EXPECT_EQ(bicubic.patches.method, "bicubic");
  EXPECT_LE(max_corner_distance(bicubic.patches, mesh), 1e-14);
  EXPECT_THROW(build_biquartic_surface(mesh, std::vector<Eigen::Vector3d>(3)), InputError);
}

TEST(PublicApi, WritesAndReadsBack) {
  const std::filesystem::path folder = scratch_folder("write_read");
  const CoonsSurface surface = build_coons_surface(test::corpus_soup("generated/cube.obj"));
  const PatchSet& set = surface.patches;

  for (const char* name : {"cube.msp", "cube.mspb"}) {
    write_result(set, folder / name, {"cube.obj"});
    const PatchSet native = read_result(folder / name);
    expect_same_patches(native, set);
    EXPECT_EQ(native.adjacency.size(), set.adjacency.size()) << name;
  }

  // STEP and IGES hold the patches exactly: compare points at parameters inside each patch.
  for (const char* name : {"cube.step", "cube.iges"}) {
    write_result(set, folder / name);
    const PatchSet cad = read_result(folder / name);
    ASSERT_EQ(cad.patches.size(), set.patches.size()) << name;
    double worst = 0;
    for (std::size_t i = 0; i < set.patches.size(); ++i)
      for (const double u : {0.0, 0.3, 0.77, 1.0})
        for (const double v : {0.0, 0.45, 0.9, 1.0}) {
          const BSplineSurface& a = set.patches[i].surface;
          const BSplineSurface& b = cad.patches[i].surface;
          const auto at = [u, v](const BSplineSurface& s) {
            return s.evaluate(s.u_start() + u * (s.u_end() - s.u_start()),
                              s.v_start() + v * (s.v_end() - s.v_start()));
          };
          worst = std::max(worst, (at(a) - at(b)).norm());
        }
    EXPECT_LE(worst, 1e-12) << name;
  }

  // A 5 x 5 grid per patch, welded: a closed cube of 6 * 3^2 interior, 12 * 3 edge and 8 corner
  // vertices, 6 * 4^2 * 2 triangles.
  write_result(set, folder / "cube.obj", {"cube.obj", 5});
  std::ifstream obj(folder / "cube.obj");
  int vertices = 0, faces = 0;
  for (std::string line; std::getline(obj, line);) {
    vertices += line.rfind("v ", 0) == 0;
    faces += line.rfind("f ", 0) == 0;
  }
  EXPECT_EQ(vertices, 6 * 9 + 12 * 3 + 8);
  EXPECT_EQ(faces, 6 * 16 * 2);

  try {
    write_result(set, folder / "cube.stl");
    ADD_FAILURE() << "an unknown extension was written";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(".step"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(folder / "cube.stl"));
  EXPECT_THROW(read_result(folder / "missing.msp"), InputError);
  EXPECT_EQ(result_file_extensions(), (std::vector<std::string>{".msp", ".mspb", ".step", ".stp",
                                                                ".igs", ".iges", ".obj", ".ply"}));
}

std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A library user writes build_coons_source's patches without holding them: the bytes of the
// held build written from its PatchSet, read back as those patches; the formats that need every
// patch at once are refused, naming the ones that stream, and leave no file.
TEST(PublicApi, WritesAPatchSourceToTheNativeFormats) {
  const std::filesystem::path folder = scratch_folder("write_source");
  const PolygonSoup soup = test::corpus_soup("generated/torus_10x8_tri3quads.obj");
  const CoonsSurface held = build_coons_surface(soup);
  const CoonsSource source = build_coons_source(soup);
  for (const char* extension : {".msp", ".mspb"}) {
    const std::filesystem::path from_set = folder / (std::string("set") + extension);
    const std::filesystem::path from_source = folder / (std::string("source") + extension);
    write_result(held.patches, from_set, {"torus.obj"});
    write_result(*source.patches, from_source, {"torus.obj"});
    const std::string bytes = file_bytes(from_source);
    EXPECT_FALSE(bytes.empty()) << extension;
    EXPECT_EQ(bytes, file_bytes(from_set)) << extension;
    const PatchSet read = read_result(from_source);
    expect_same_patches(read, held.patches);
    EXPECT_EQ(read.adjacency.size(), held.patches.adjacency.size()) << extension;
  }
  for (const char* name : {"source.step", "source.igs", "source.obj", "source.ply", "source.stl"}) {
    try {
      write_result(*source.patches, folder / name);
      ADD_FAILURE() << name << " was written from a patch source";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("only .msp and .mspb"), std::string::npos) << message;
      EXPECT_NE(message.find("PatchSet"), std::string::npos) << message;
    }
    EXPECT_FALSE(std::filesystem::exists(folder / name)) << name;
  }
}

TEST(PublicApi, CoonsRefusesAnOpenMeshNamingTheProblem) {
  PolygonSoup soup = test::corpus_soup("generated/cube.obj");
  soup.faces.pop_back();
  soup.corner_normals.pop_back();
  for (const bool from_soup : {true, false}) {
    try {
      if (from_soup)
        build_coons_surface(soup);
      else
        build_coons_surface(PolyMesh(soup));
      ADD_FAILURE() << "an open mesh was accepted";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("open: 4 boundary edges in 1 loops"), std::string::npos) << message;
    }
  }
}

// The fairness reference: the Catmull-Clark limit of a closed quad mesh, sampled.
TEST(PublicApi, SamplesTheSubdivisionReference) {
  const PolyMesh mesh(test::corpus_soup("generated/cubesphere_4.obj"));
  const CatmullClarkLimit limit(mesh);
  const CurvatureSamples samples = subdivision_curvature_samples(mesh, limit, {4, 4});
  EXPECT_EQ(samples.kh.size(), mesh.num_faces() * 16);
  EXPECT_GT(percentiles(samples.kh).p99, 0.0);
  EXPECT_TRUE(limit.vertex_normal(VertexId(0)).has_value());
}

// A file vertex no face uses is dropped when the mesh is built, so the patches number vertices
// without it; the shape measures look the patches' vertices up in the same numbering. bob_small
// with one such vertex first: every shape figure as without it (its flipped caps' patches name
// their triangles by vertex numbers, Patch::face_corners).
TEST(PublicApi, AnUnusedVertexInTheFileChangesNoShapeFigure) {
  const PolygonSoup soup =
      read_polygon_soup(std::string(MESHSPLINE_TEST_DATA) + "/../../corpus/real/bob_small.ply");
  PolygonSoup shifted = soup;
  shifted.positions.insert(shifted.positions.begin(), Eigen::Vector3d(100, 100, 100));
  for (auto& face : shifted.faces) {
    for (VertexId& v : face) v = VertexId(v.index() + 1);
  }
  const CoonsSurface plain = build_coons_surface(soup);
  const CoonsSurface with_unused = build_coons_surface(shifted);
  ASSERT_EQ(plain.patches.patches.size(), with_unused.patches.patches.size());
  const auto on_flipped = [](const Patch& p) {
    return !p.face.valid() && p.face_corners[0].valid();
  };
  EXPECT_TRUE(std::any_of(with_unused.patches.patches.begin(), with_unused.patches.patches.end(),
                          on_flipped));
  const ShapeReport a = measure_shape(plain.patches, &soup);
  const ShapeReport b = measure_shape(with_unused.patches, &shifted);
  EXPECT_NEAR(b.dev_max, a.dev_max, 1e-12 * a.dev_max);
  EXPECT_NEAR(b.dev_p99, a.dev_p99, 1e-12 * a.dev_p99);
  EXPECT_NEAR(b.kh.p99, a.kh.p99, 1e-12 * a.kh.p99);
  EXPECT_LT(a.dev_max, 0.5);
}

// Invariance under scaling, rotation and translation, for every mesh method: the shape figures
// are the same and the continuity figures stay at rounding level. Moved 1e6 from the origin
// (about 3e5 D), the patches are built near it and moved back, so the only digits lost are those
// of the stored control points (about 1e-10 absolute): G1 went from 4e-8 rad to 6e-9 and G2
// from 3.6e-6 to 6.7e-7 on the g2 torus, and the sampled curvature, from second derivatives of
// those points (a degree-11 patch's scale them by about 1000), agrees to 1.0e-7 relative there
// (2e-8 with the Coons interiors), dev to 2.5e-9.
// D is the bounding-box diagonal, which a rotation changes, so figures over D are compared only
// under scaling and translation.
TEST(PublicApi, FiguresAreInvariantUnderScalingRotationAndTranslation) {
  const PolygonSoup original = test::corpus_soup("generated/torus_10x8.obj");
  const Eigen::Matrix3d rotation =
      (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())).toRotationMatrix();
  struct Motion {
    const char* name;
    std::function<Eigen::Vector3d(const Eigen::Vector3d&)> apply;
    double shape_tolerance;  // relative, on dev, kh p99 and the Hausdorff distance
    bool is_rotation;        // turns the file's normals too, and changes D
  };
  const std::vector<Motion> motions = {
      {"scaled by 1e-6", [](const Eigen::Vector3d& p) { return Eigen::Vector3d(1e-6 * p); }, 1e-12,
       false},
      {"scaled by 1e6", [](const Eigen::Vector3d& p) { return Eigen::Vector3d(1e6 * p); }, 1e-12,
       false},
      {"rotated", [&](const Eigen::Vector3d& p) { return Eigen::Vector3d(rotation * p); }, 1e-12,
       true},
      {"moved by 1e6",
       [](const Eigen::Vector3d& p) { return Eigen::Vector3d(p + Eigen::Vector3d::Constant(1e6)); },
       3e-7, false}};
  const auto figures = [](const PolygonSoup& soup, const std::string& method) {
    const PatchSet patches =
        method == "biquartic" ? build_biquartic_surface(PolyMesh(soup)).patches
                              : build_coons_surface(soup, {method == "g2" ? CoonsContinuity::kG2
                                                                          : CoonsContinuity::kG1})
                                    .patches;
    const PolyMesh mesh(soup);
    const ContinuityReport continuity =
        check_continuity(patches, mesh.positions(), vertex_normals(mesh).normals);
    return std::pair(continuity, measure_shape(patches, &soup));
  };
  for (const std::string method : {"g2", "g1", "biquartic"}) {
    const auto [continuity, shape] = figures(original, method);
    for (const Motion& motion : motions) {
      PolygonSoup soup = original;
      for (Eigen::Vector3d& p : soup.positions) p = motion.apply(p);
      if (motion.is_rotation)
        for (Eigen::Vector3d& n : soup.normals) n = rotation * n;
      const auto [moved, moved_shape] = figures(soup, method);
      const std::string what = method + " " + motion.name;
      EXPECT_LT(moved.maxima.g1.value, 1e-8) << what;
      EXPECT_LT(moved.maxima.vertex_g1.value, 1e-8) << what;
      if (method == "g2") {
        EXPECT_LT(moved.maxima.g2_rel.value, 1e-6) << what;
      }
      EXPECT_LT(moved.maxima.g0.value, 1e-12) << what;
      EXPECT_LT(moved.interpolation->position_max, 1e-15) << what;
      EXPECT_LT(moved.interpolation->normal_max, 1e-8) << what;
      const auto near = [&](double a, double b) {
        return std::abs(a - b) <= motion.shape_tolerance * std::abs(b);
      };
      EXPECT_PRED2(near, moved_shape.dev_max, shape.dev_max) << what;
      EXPECT_PRED2(near, moved_shape.kh.p99, shape.kh.p99) << what;
      if (!motion.is_rotation) {
        EXPECT_PRED2(near, *moved_shape.hausdorff_rel, *shape.hausdorff_rel) << what;
      }
    }
  }
}

}  // namespace
}  // namespace meshspline
