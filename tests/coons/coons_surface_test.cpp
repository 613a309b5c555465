#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "meshspline/coons.hpp"
#include "meshspline/error.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/mesh_normals.hpp"
#include "meshspline/mesh_soup.hpp"
#include "support/pyramid.hpp"

namespace meshspline {
namespace {

PolygonSoup corpus(const std::string& name) {
  return read_polygon_soup(std::string(MESHSPLINE_TEST_DATA) + "/corpus/" + name);
}

// Largest distance and angle between each patch corner that carries an input vertex and that
// vertex's position and normal in `vertices`.
struct CornerAgreement {
  double distance = 0;
  double angle = 0;
  int corners = 0;
};

CornerAgreement corner_agreement(const PatchSet& patches,
                                 const CoonsInterpolatedVertices& vertices) {
  CornerAgreement agreement;
  for (const Patch& patch : patches.patches) {
    const BSplineSurface& s = patch.surface;
    const std::array<double, 4> u = {s.u_start(), s.u_end(), s.u_end(), s.u_start()};
    const std::array<double, 4> v = {s.v_start(), s.v_start(), s.v_end(), s.v_end()};
    for (int k = 0; k < 4; ++k) {
      if (!patch.corners[k].valid()) continue;
      const std::size_t id = patch.corners[k].index();
      const SurfacePartials d =
          s.derivatives(u[k], v[k], 1, 1, k == 1 || k == 2 ? KnotSide::kLeft : KnotSide::kRight,
                        k >= 2 ? KnotSide::kLeft : KnotSide::kRight);
      const Eigen::Vector3d normal = d(1, 0).cross(d(0, 1)).normalized();
      agreement.distance = std::max(agreement.distance, (d(0, 0) - vertices.positions[id]).norm());
      agreement.angle = std::max(
          agreement.angle,
          std::atan2(normal.cross(vertices.normals[id]).norm(), normal.dot(vertices.normals[id])));
      ++agreement.corners;
    }
  }
  return agreement;
}

// The cube's file normals point away from its centre, (+-1, +-1, +-1) / sqrt(3): the figures
// carry them, in PolyMesh's numbering, and the patch corners interpolate them.
TEST(CoonsSurface, InterpolatedVerticesAreTheInputVerticesWithTheFileNormals) {
  const PolygonSoup soup = corpus("generated/cube.obj");
  const CoonsSurface surface = build_coons_surface(soup);
  const PolyMesh mesh(soup);
  ASSERT_EQ(surface.vertices.positions.size(), mesh.num_vertices());
  ASSERT_EQ(surface.vertices.normals.size(), mesh.num_vertices());
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v) {
    EXPECT_EQ(surface.vertices.positions[v], mesh.positions()[v]) << "vertex " << v;
    EXPECT_LT((surface.vertices.normals[v] - mesh.positions()[v] / std::sqrt(3.0)).norm(), 1e-15)
        << "vertex " << v;
  }
  const CornerAgreement agreement = corner_agreement(surface.patches, surface.vertices);
  EXPECT_EQ(agreement.corners, 24);
  EXPECT_EQ(agreement.distance, 0.0);
  EXPECT_LT(agreement.angle, 1e-12);
}

// A mesh that is quadrangulated (cutcube: added vertices, file normals) and one without file
// normals (genus2_voxels: Sec. 4's estimate): the input vertices only, with vertex_normals', in the
// held and the streamed build alike.
TEST(CoonsSurface, InterpolatedVerticesLeaveOutAddedVertices) {
  for (const char* name : {"generated/cutcube.obj", "extra/genus2_voxels.obj"}) {
    const PolygonSoup soup = corpus(name);
    const PolyMesh mesh(soup);
    const std::vector<Eigen::Vector3d> normals = vertex_normals(mesh).normals;
    const CoonsSurface surface = build_coons_surface(soup);
    const CoonsSource source = build_coons_source(soup);
    EXPECT_EQ(surface.vertices.positions, mesh.positions()) << name;
    EXPECT_EQ(surface.vertices.normals, normals) << name;
    EXPECT_EQ(source.vertices.positions, mesh.positions()) << name;
    EXPECT_EQ(source.vertices.normals, normals) << name;
    const CornerAgreement agreement = corner_agreement(surface.patches, surface.vertices);
    EXPECT_GT(agreement.corners, 0) << name;
    EXPECT_LT(agreement.distance, 1e-13) << name;
    EXPECT_LT(agreement.angle, 1e-12) << name;
  }
}

// A vertex no face uses is not one of the mesh's: the numbering is PolyMesh's, as the patch
// corners', not the file's.
TEST(CoonsSurface, InterpolatedVerticesAreNumberedAsPolyMeshNumbersThem) {
  PolygonSoup soup = corpus("generated/cube.obj");
  soup.positions.insert(soup.positions.begin(), Eigen::Vector3d(5, 5, 5));
  soup.vertex_lines.clear();
  for (auto& face : soup.faces)
    for (VertexId& v : face) v = VertexId(v.index() + 1);
  const PolyMesh mesh(soup);
  ASSERT_EQ(mesh.num_vertices(), 8u);
  const CoonsSurface surface = build_coons_surface(soup);
  EXPECT_EQ(surface.vertices.positions, mesh.positions());
  const CornerAgreement agreement = corner_agreement(surface.patches, surface.vertices);
  EXPECT_EQ(agreement.corners, 24);
  EXPECT_EQ(agreement.distance, 0.0);
  EXPECT_LT(agreement.angle, 1e-12);
}

// The construction is free of the unit of length: every choice it makes among unknowns of
// different dimensions (least changes, minimum-norm solutions of Sec. 6.5-6.6) measures them in
// lengths of the vertex's own scale, so the surface of the mesh scaled by s is s times the
// surface. (Before: catmark_toroidal_tet scaled by 100 strayed 0.31 face sizes from its faces, by
// 0.01 0.71, unscaled 0.54.)
TEST(CoonsSurface, ScalingTheMeshScalesTheSurface) {
  for (const char* name : {"real/catmark_toroidal_tet.obj", "generated/cutcube.obj"}) {
    const PolygonSoup soup = corpus(name);
    const CoonsSurface unscaled = build_coons_surface(soup);
    for (const double scale : {1e-3, 1e3}) {
      PolygonSoup scaled = soup;
      for (Eigen::Vector3d& p : scaled.positions) p *= scale;
      const CoonsSurface surface = build_coons_surface(scaled);
      ASSERT_EQ(surface.patches.patches.size(), unscaled.patches.patches.size()) << name;
      double largest = 0, size = 0;
      for (std::size_t i = 0; i < surface.patches.patches.size(); ++i) {
        const std::vector<Eigen::Vector3d>& a = surface.patches.patches[i].surface.control_points();
        const std::vector<Eigen::Vector3d>& b =
            unscaled.patches.patches[i].surface.control_points();
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t k = 0; k < a.size(); ++k) {
          largest = std::max(largest, (a[k] / scale - b[k]).norm());
          size = std::max(size, b[k].norm());
        }
      }
      EXPECT_LT(largest, 1e-9 * size) << name << " scaled by " << scale;
    }
  }
}

// Bit for bit the same patches.
void expect_same_patches(const PatchSet& a, const PatchSet& b) {
  ASSERT_EQ(a.patches.size(), b.patches.size());
  for (std::size_t p = 0; p < a.patches.size(); ++p)
    EXPECT_EQ(a.patches[p].surface.control_points(), b.patches[p].surface.control_points()) << p;
}

// The message of the InputError the build with --normals file refuses the soup with ("no error"
// if it builds).
std::string file_policy_error(const PolygonSoup& soup) {
  CoonsOptions file;
  file.normals = NormalPolicy::kFile;
  try {
    build_coons_surface(soup, file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// The cube with the normal at corner 6, (1, 1, 1), flipped: auto interpolates the estimate (the
// diagonal again, so the cube's own surface), estimated ignores every file normal (the build of
// the same mesh without normals), file keeps the flipped one and is refused: it points against
// the orientation of the star's corners.
TEST(CoonsSurface, NormalPolicies) {
  PolygonSoup soup = corpus("generated/cube.obj");
  const CoonsSurface exact = build_coons_surface(soup);
  EXPECT_TRUE(exact.replaced_normals.empty());
  soup.normals[6] = -soup.normals[6];
  const CoonsSurface replaced = build_coons_surface(soup);
  ASSERT_EQ(replaced.replaced_normals.size(), 1u);
  EXPECT_EQ(replaced.replaced_normals[0].vertex, VertexId(6));
  EXPECT_EQ(replaced.replaced_normals[0].defect, NormalDefect::kFacingAway);
  EXPECT_NEAR((replaced.vertices.normals[6] - Eigen::Vector3d(1, 1, 1).normalized()).norm(), 0,
              1e-15);
  expect_same_patches(replaced.patches, exact.patches);

  const std::string refused = file_policy_error(soup);
  EXPECT_NE(refused.find("mesh vertex 6 (0-based): vertex star: the normal points against the "
                         "star's orientation"),
            std::string::npos)
      << refused;

  CoonsOptions estimated;
  estimated.normals = NormalPolicy::kEstimated;
  const CoonsSurface ignored = build_coons_surface(soup, estimated);
  EXPECT_TRUE(ignored.replaced_normals.empty());
  soup.normals.clear();
  soup.corner_normals.clear();
  expect_same_patches(ignored.patches, build_coons_surface(soup).patches);
}

// Faces that name normals the file does not define: auto builds with estimated normals, file
// refuses with the reader's message.
TEST(CoonsSurface, DanglingNormalIndices) {
  PolygonSoup soup = corpus("generated/cube.obj");
  soup.normals.clear();
  soup.corner_normals.clear();
  soup.dangling_normal_corners = 24;
  soup.dangling_normal = "cube.obj:12: face corner 1 refers to normal 4, but 0 normals are defined";
  EXPECT_EQ(build_coons_surface(soup).patches.patches.size(), 6u);
  EXPECT_EQ(file_policy_error(soup), soup.dangling_normal);
}

// OpenSubdiv's catmark_pyramid (apex (0, 0, 2) over a square, every `vn` zero): Sec. 4's normals
// at the base corners lie in the base's plane, so the base's edges at a corner project onto one
// line of the tangent plane (the star folds). auto and estimated take the angle-weighted normal
// there and build; file keeps Sec. 4's, where the base corners are T-corners (split, Sec. 5.2)
// and the folded stars' corner angles are spread over their tangent planes (vertex_frame).
TEST(CoonsSurface, PyramidBuildsWithTheConsistentEstimate) {
  const PolygonSoup soup = test::pyramid_soup();
  const CoonsSurface surface = build_coons_surface(soup);
  EXPECT_EQ(surface.patches.patches.size(), 16u);
  CoonsOptions file;
  file.normals = NormalPolicy::kFile;
  // The base's corners are T-corners in the Sec. 4 tangent planes: the base is split there.
  EXPECT_EQ(build_coons_surface(soup, file).patches.patches.size(), 18u);
}

}  // namespace
}  // namespace meshspline
