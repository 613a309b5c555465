#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "meshspline/coons.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/mesh_normals.hpp"
#include "meshspline/mesh_soup.hpp"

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

}  // namespace
}  // namespace meshspline
