#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "mesh_test_data.hpp"
#include "meshspline/mesh_normals.hpp"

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

}  // namespace
}  // namespace meshspline
