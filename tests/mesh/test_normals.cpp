#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "mesh_test_data.hpp"
#include "meshspline/error.hpp"
#include "meshspline/mesh_normals.hpp"
#include "support/pyramid.hpp"

namespace meshspline {
namespace {

double angle_degrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / M_PI;
}

// Largest angle between the estimated normals and the exact ones the file gives.
double estimation_error(const char* file) {
  const PolyMesh mesh(read_polygon_soup(test::corpus(file)));
  const std::vector<Eigen::Vector3d> estimated = estimated_vertex_normals(mesh);
  const VertexNormals exact = vertex_normals(mesh);
  EXPECT_EQ(exact.source, NormalSource::kFile);
  double worst = 0.0;
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v) {
    EXPECT_NEAR(estimated[v].norm(), 1.0, 1e-15);
    worst = std::max(worst, angle_degrees(estimated[v], exact.normals[v]));
  }
  return worst;
}

// By symmetry the Sec. 4 normal at a cube corner is the diagonal direction, which is also the
// exact normal cube.obj gives.
TEST(EstimatedNormals, CubeCornersPointAlongTheDiagonals) {
  EXPECT_LT(estimation_error("generated/cube.obj"), 1e-12);
}

// On the cube-sphere with 2 x 2 quads per side and on the tori the one-ring is symmetric about
// the exact normal, so the estimate is exact; on the finer cube-spheres it is not, and the error
// must fall as the mesh is refined (measured: 5.04 degrees at 4 x 4, 1.37 at 8 x 8).
TEST(EstimatedNormals, ExactOnSymmetricRings) {
  EXPECT_LT(estimation_error("generated/cubesphere_2.obj"), 1e-12);
  EXPECT_LT(estimation_error("generated/torus_10x8.obj"), 1e-12);
  EXPECT_LT(estimation_error("generated/torus_20x16.obj"), 1e-12);
}

TEST(EstimatedNormals, ConvergeOnCubeSpheres) {
  const double e4 = estimation_error("generated/cubesphere_4.obj");
  const double e8 = estimation_error("generated/cubesphere_8.obj");
  EXPECT_LT(e8, 0.5 * e4);
  EXPECT_GT(e8, 0.0);
}

// A flat grid, boundary and corner vertices included: every estimate is the plane's normal.
TEST(EstimatedNormals, FlatGridIncludingItsBoundary) {
  PolygonSoup soup;
  const int n = 4;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) soup.positions.emplace_back(i + 0.1 * j * j, j, 2.0);
  }
  for (int j = 0; j + 1 < n; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i;
      soup.faces.push_back({VertexId(a), VertexId(a + 1), VertexId(a + n + 1), VertexId(a + n)});
    }
  }
  const PolyMesh mesh(soup);
  for (const Eigen::Vector3d& normal : estimated_vertex_normals(mesh)) {
    EXPECT_NEAR((normal - Eigen::Vector3d(0, 0, 1)).norm(), 0.0, 1e-15);
  }
  const VertexNormals normals = vertex_normals(mesh);
  EXPECT_EQ(normals.source, NormalSource::kEstimated);
  EXPECT_EQ(normals.estimated, mesh.num_vertices());
}

// A flat-shaded cube: each corner carries its face's axis normal. The average at a cube corner
// is the diagonal, at acos(1/sqrt 3) from each axis.
TEST(VertexNormals, AveragesDisagreeingCorners) {
  PolygonSoup soup = read_polygon_soup(test::corpus("generated/cube.obj"));
  soup.normals.clear();
  soup.corner_normals.assign(soup.faces.size(), {});
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    const auto& face = soup.faces[f];
    Eigen::Vector3d n =
        (soup.positions[face[1].index()] - soup.positions[face[0].index()])
            .cross(soup.positions[face[2].index()] - soup.positions[face[1].index()])
            .normalized();
    soup.normals.push_back(n);
    soup.corner_normals[f].assign(face.size(), static_cast<std::int32_t>(f));
  }
  const PolyMesh mesh(soup);
  const VertexNormals normals = vertex_normals(mesh);
  EXPECT_EQ(normals.source, NormalSource::kFile);
  EXPECT_EQ(normals.agreement.disagreeing_vertices, 8u);
  EXPECT_NEAR(normals.agreement.max_angle_degrees, std::acos(1.0 / std::sqrt(3.0)) * 180.0 / M_PI,
              1e-12);
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v) {
    EXPECT_NEAR((normals.normals[v] - mesh.position(VertexId(v)).normalized()).norm(), 0.0, 1e-15);
  }
}

TEST(VertexNormals, FallsBackToEstimatesWhereTheFileHasNone) {
  PolygonSoup soup = read_polygon_soup(test::corpus("generated/cube.obj"));
  for (auto& corners : soup.corner_normals) {
    for (std::size_t k = 0; k < corners.size(); ++k) {
      if (soup.faces[&corners - &soup.corner_normals[0]][k] == VertexId(6)) corners[k] = -1;
    }
  }
  const VertexNormals normals = vertex_normals(PolyMesh(soup));
  EXPECT_EQ(normals.source, NormalSource::kFileAndEstimated);
  EXPECT_EQ(normals.estimated, 1u);
  EXPECT_NEAR((normals.normals[6] - Eigen::Vector3d(1, 1, 1).normalized()).norm(), 0.0, 1e-12);
}

// The generated cube (exact normals, the corner diagonals) with vertex 6's normal replaced.
PolygonSoup cube_with_normal_6(const Eigen::Vector3d& normal) {
  PolygonSoup soup = read_polygon_soup(test::corpus("generated/cube.obj"));
  soup.normals[6] = normal;
  return soup;
}

// Flipped, the normal at corner (1, 1, 1) is acos(-1 / sqrt 3) = 125.26 degrees from each of its
// three faces: auto replaces it by the estimate (the diagonal again) and names it; file keeps it.
TEST(NormalPolicy, AutoReplacesAFlippedFileNormal) {
  const PolyMesh mesh(cube_with_normal_6(-Eigen::Vector3d(1, 1, 1).normalized()));
  const VertexNormals normals = vertex_normals(mesh, NormalPolicy::kAuto);
  ASSERT_EQ(normals.replaced.size(), 1u);
  EXPECT_EQ(normals.replaced[0].vertex, VertexId(6));
  EXPECT_EQ(normals.replaced[0].defect, NormalDefect::kFacingAway);
  EXPECT_NEAR(normals.replaced[0].degrees, std::acos(-1 / std::sqrt(3.0)) * 180 / M_PI, 1e-12);
  EXPECT_EQ(normals.estimated, 1u);
  EXPECT_EQ(normals.source, NormalSource::kFileAndEstimated);
  EXPECT_NEAR((normals.normals[6] - Eigen::Vector3d(1, 1, 1).normalized()).norm(), 0.0, 1e-15);
  const std::string warning = describe_replaced_normals(
      normals.replaced, mesh.num_vertices(), read_polygon_soup(test::corpus("generated/cube.obj")),
      NormalPolicy::kAuto);
  EXPECT_EQ(warning.find("the file's normal is not used at 1 of 8 vertices, estimated there "
                         "instead: vertex 6 (line 10) is 125.26"),
            0u)
      << warning;

  const VertexNormals file = vertex_normals(mesh, NormalPolicy::kFile);
  EXPECT_TRUE(file.replaced.empty());
  EXPECT_NEAR((file.normals[6] + Eigen::Vector3d(1, 1, 1).normalized()).norm(), 0.0, 1e-15);
}

// 92 degrees from the face x = 1 (normal (1, 0, 0)) and 2 degrees from the face y = 1: one face
// is enough to replace it.
TEST(NormalPolicy, AutoReplacesANormalMoreThan90DegreesFromOneFace) {
  const double a = 92 * M_PI / 180;
  const PolyMesh mesh(cube_with_normal_6({std::cos(a), std::sin(a), 0}));
  const VertexNormals normals = vertex_normals(mesh, NormalPolicy::kAuto);
  ASSERT_EQ(normals.replaced.size(), 1u);
  EXPECT_NEAR(normals.replaced[0].degrees, 92, 1e-12);
  EXPECT_TRUE(vertex_normals(mesh, NormalPolicy::kFile).replaced.empty());
}

TEST(NormalPolicy, EstimatedIgnoresTheFilesNormals) {
  PolygonSoup soup = cube_with_normal_6(-Eigen::Vector3d(1, 1, 1).normalized());
  const VertexNormals with = vertex_normals(PolyMesh(soup), NormalPolicy::kEstimated);
  soup.normals.clear();
  soup.corner_normals.clear();
  const VertexNormals without = vertex_normals(PolyMesh(soup), NormalPolicy::kAuto);
  EXPECT_EQ(with.normals, without.normals);
  EXPECT_EQ(with.source, NormalSource::kEstimated);
  EXPECT_TRUE(with.replaced.empty());
}

// Sec. 4's normal at a base corner of the pyramid with apex (0, 0, 2) over the square
// (+-2, 0, 0), (0, +-2, 0) is horizontal, (1, 0, 0) at (2, 0, 0): 90 degrees from the base.
// auto and estimated take the angle-weighted normal there, less than 90 degrees from every face.
TEST(NormalPolicy, PyramidBaseCornersGetANormalFacingEveryFace) {
  const PolygonSoup soup = test::pyramid_soup();
  const PolyMesh mesh(soup);
  EXPECT_EQ(estimated_vertex_normals(mesh)[2], Eigen::Vector3d(1, 0, 0));
  const VertexNormals normals = vertex_normals(mesh, NormalPolicy::kAuto);
  for (std::size_t v = 1; v < 5; ++v) {
    EXPECT_GT(normals.normals[v].dot(Eigen::Vector3d(0, 0, -1)), 0.1) << v;
    EXPECT_GT(normals.normals[v].dot(mesh.position(VertexId(v)).normalized()), 0.1) << v;
  }
  EXPECT_EQ(normals.normals[0], Eigen::Vector3d(0, 0, 1));  // Sec. 4's, which faces every face
  EXPECT_EQ(vertex_normals(mesh, NormalPolicy::kFile).normals[2], Eigen::Vector3d(1, 0, 0));
}

// A boundary vertex on a steep ridge along y: the left slope's faces (normal (-sin a, 0, cos a),
// a = 80 degrees) span 180 degrees at the vertex, the one right face (sin a, 0, cos a) 0.2 rad.
// Sec. 4's and the angle-weighted normal lean left by more than 90 degrees from the right face;
// the cone centre, the bisector (0, 0, 1), is 80 degrees from both slopes.
TEST(NormalPolicy, SteepRidgeGetsTheConeCentre) {
  const double a = 80 * M_PI / 180;
  const Eigen::Vector3d y(0, 1, 0), left(-std::cos(a), 0, -std::sin(a)),
      right(std::cos(a), 0, -std::sin(a));
  PolygonSoup soup;
  soup.positions.emplace_back(0, 0, 0);
  for (int j = 0; j <= 4; ++j)
    soup.positions.push_back(std::cos(j * M_PI / 4) * y + std::sin(j * M_PI / 4) * left);
  soup.positions.push_back(std::cos(0.2) * y + std::sin(0.2) * right);
  for (int j = 1; j <= 4; ++j) soup.faces.push_back({VertexId(0), VertexId(j), VertexId(j + 1)});
  soup.faces.push_back({VertexId(0), VertexId(6), VertexId(1)});
  const PolyMesh mesh(soup);
  const Eigen::Vector3d right_normal(std::sin(a), 0, std::cos(a));
  EXPECT_LT(estimated_vertex_normals(mesh)[0].dot(right_normal), 0);
  const Eigen::Vector3d n = vertex_normals(mesh, NormalPolicy::kEstimated).normals[0];
  EXPECT_NEAR((n - Eigen::Vector3d(0, 0, 1)).norm(), 0, 1e-12);
}

// `f 1//1 ...` without `vn` lines: the mesh is read (positions and faces kept), the corners have
// no normal, and only the file policy refuses, with the reader's message.
TEST(NormalPolicy, DanglingNormalIndicesAreAbsentNormals) {
  const std::filesystem::path path = test::scratch_file(
      "dangling.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1//1 2//2 3//3\nf 1//1 3//3 4//4\n");
  const PolygonSoup soup = read_polygon_soup(path);
  EXPECT_EQ(soup.positions.size(), 4u);
  ASSERT_EQ(soup.faces.size(), 2u);
  EXPECT_EQ(soup.faces[1], (std::vector<VertexId>{VertexId(0), VertexId(2), VertexId(3)}));
  EXPECT_TRUE(soup.corner_normals.empty());
  EXPECT_EQ(soup.dangling_normal_corners, 6u);
  const std::string message =
      path.string() + ":5: face corner 1 refers to normal 1, but 0 normals are defined";
  EXPECT_EQ(soup.dangling_normal, message);
  try {
    require_defined_normals(soup, NormalPolicy::kFile);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.what(), message);
  }
  EXPECT_NO_THROW(require_defined_normals(soup, NormalPolicy::kAuto));
  EXPECT_NO_THROW(require_defined_normals(soup, NormalPolicy::kEstimated));
  const PolyMesh mesh(soup);
  const VertexNormals normals = vertex_normals(mesh, NormalPolicy::kAuto);
  EXPECT_EQ(normals.source, NormalSource::kEstimated);
  EXPECT_EQ(normals.normals[1], Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(describe_replaced_normals(normals.replaced, 4, soup, NormalPolicy::kAuto),
            "6 face corners name normals the file does not define (" + message +
                "), so every normal is estimated");
  EXPECT_EQ(describe_replaced_normals(normals.replaced, 4, soup, NormalPolicy::kEstimated), "");
}

// Some corners dangle, the others name a defined normal: those are kept, the dangling ones are
// none, and the vertex that has no other corner gets the estimate.
TEST(NormalPolicy, DanglingAmongDefinedNormals) {
  const std::filesystem::path path = test::scratch_file(
      "some_dangling.obj",
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\nf 1//1 3//1 4//7\n");
  const PolygonSoup soup = read_polygon_soup(path);
  EXPECT_EQ(soup.dangling_normal_corners, 1u);
  EXPECT_EQ(soup.corner_normals[1], (std::vector<std::int32_t>{0, 0, -1}));
  const VertexNormals normals = vertex_normals(PolyMesh(soup), NormalPolicy::kAuto);
  ASSERT_EQ(normals.replaced.size(), 1u);
  EXPECT_EQ(normals.replaced[0].vertex, VertexId(3));
  EXPECT_EQ(normals.replaced[0].defect, NormalDefect::kMissing);
}

TEST(NormalPolicy, Names) {
  EXPECT_EQ(normal_policy("auto", "--normals"), NormalPolicy::kAuto);
  EXPECT_EQ(normal_policy("file", "--normals"), NormalPolicy::kFile);
  EXPECT_EQ(normal_policy("estimated", "--normals"), NormalPolicy::kEstimated);
  try {
    normal_policy("given", "--normals");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--normals must be auto, file or estimated, not 'given'");
  }
}

}  // namespace
}  // namespace meshspline
