// Sec. 5.1-5.2 on corpus meshes: every face ends a quad, each input k-gon (k != 4) becomes k
// quads or more, provenance and normals of the input vertices are kept, added vertices lie near
// the sampled surface, and quad meshes come back unchanged.
#include "coons/quadrangulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "meshspline/mesh_normals.hpp"
#include "meshspline/mesh_soup.hpp"

namespace meshspline::coons {
namespace {

PolyMesh corpus(const std::string& name) {
  return PolyMesh(read_polygon_soup(std::filesystem::path(MESHSPLINE_TEST_DATA) / "corpus" / name));
}

void expect_quad_mesh(const PolyMesh& input, const QuadMesh& quads) {
  const PolyMesh& q = quads.mesh;
  EXPECT_TRUE(q.is_closed());
  ASSERT_EQ(quads.source_face.size(), q.num_faces());
  ASSERT_EQ(quads.source_vertex.size(), q.num_vertices());
  ASSERT_EQ(quads.source_edge.size(), q.num_edges());
  std::map<std::size_t, std::size_t> quads_per_face;
  for (std::size_t f = 0; f < q.num_faces(); ++f) {
    EXPECT_EQ(q.degree(FaceId(f)), 4u) << f;
    ASSERT_TRUE(quads.source_face[f].valid());
    ++quads_per_face[quads.source_face[f].index()];
  }
  for (std::size_t f = 0; f < input.num_faces(); ++f) {
    const std::size_t k = input.degree(FaceId(f));
    EXPECT_GE(quads_per_face[f], k == 4 ? 1 : k) << "face " << f;
  }
  // V - E + F is kept (same topology).
  EXPECT_EQ(static_cast<long>(q.num_vertices()) - static_cast<long>(q.num_edges()) +
                static_cast<long>(q.num_faces()),
            static_cast<long>(input.num_vertices()) - static_cast<long>(input.num_edges()) +
                static_cast<long>(input.num_faces()));
  const std::vector<Eigen::Vector3d> normals = vertex_normals(input).normals;
  std::size_t kept = 0;
  for (std::size_t v = 0; v < q.num_vertices(); ++v) {
    ASSERT_TRUE(quads.normals[v].has_value());
    EXPECT_NEAR(quads.normals[v]->norm(), 1.0, 1e-12);
    const VertexId source = quads.source_vertex[v];
    if (!source.valid()) continue;
    ++kept;
    EXPECT_EQ(q.position(VertexId(v)), input.position(source));
    EXPECT_LE((*quads.normals[v] - normals[source.index()]).norm(), 1e-12);
  }
  EXPECT_EQ(kept, input.num_vertices());
}

TEST(Quadrangulation, CutCubePentagonsAndTriangleBecomeQuads) {
  const PolyMesh input = corpus("generated/cutcube.obj");
  const QuadMesh quads = quadrangulate(input);
  expect_quad_mesh(input, quads);
  EXPECT_EQ(quads.mesh.num_faces(), 30u);
}

TEST(Quadrangulation, TrianglesAndPentagonsOfOtherMeshes) {
  for (const char* name : {"real/tet.obj", "real/dodecahedron_poly.obj",
                           "generated/torus_10x8_tri.obj", "generated/cubesphere_4_tri.obj"}) {
    SCOPED_TRACE(name);
    const PolyMesh input = corpus(name);
    expect_quad_mesh(input, quadrangulate(input));
  }
}

TEST(Quadrangulation, QuadMeshComesBackUnchanged) {
  const PolyMesh input = corpus("generated/torus_10x8.obj");
  const QuadMesh quads = quadrangulate(input);
  expect_quad_mesh(input, quads);
  EXPECT_EQ(quads.mesh.num_faces(), input.num_faces());
  for (std::size_t e = 0; e < quads.source_edge.size(); ++e)
    EXPECT_TRUE(quads.source_edge[e].valid());
}

// The added vertices (spanning-curve midpoints, pushed centres) of the triangulated cube-sphere
// lie near the unit sphere its vertices were sampled from.
TEST(Quadrangulation, AddedVerticesOfASphereLieNearIt) {
  const PolyMesh input = corpus("generated/cubesphere_4_tri.obj");
  const QuadMesh quads = quadrangulate(input);
  for (std::size_t v = 0; v < quads.mesh.num_vertices(); ++v) {
    if (quads.source_vertex[v].valid()) continue;
    EXPECT_NEAR(quads.mesh.position(VertexId(v)).norm(), 1.0, 0.05) << v;
  }
}

// The largest distance from the unit sphere of the central vertices (added, valence 3 on the
// triangles of cubesphere_4_tri, which are sampled from the unit sphere), and the largest angle
// between their normals and the sphere's.
std::pair<double, double> centre_errors(const QuadMesh& quads) {
  double distance = 0, angle = 0;
  for (std::size_t v = 0; v < quads.mesh.num_vertices(); ++v) {
    if (quads.source_vertex[v].valid() || quads.mesh.valence(VertexId(v)) != 3) continue;
    const Eigen::Vector3d p = quads.mesh.position(VertexId(v));
    distance = std::max(distance, std::abs(p.norm() - 1.0));
    angle = std::max(angle, std::acos(std::min(1.0, quads.normals[v]->dot(p.normalized()))));
  }
  return {distance, angle};
}

// The fitted centre is second-order accurate (its quadric has the curvature the corner normals
// imply); the paper's mean of tangent steps leaves the sphere by about reach^2 / 2.
TEST(Quadrangulation, FittedCentresOfASphereLieOnIt) {
  const PolyMesh input = corpus("generated/cubesphere_4_tri.obj");
  const std::vector<Eigen::Vector3d>& normals = input.positions();  // the unit sphere's
  QuadrangulationOptions paper;
  paper.centre = CentrePoint::paper;
  const auto [fitted_distance, fitted_angle] = centre_errors(quadrangulate(input, normals));
  const auto [paper_distance, paper_angle] = centre_errors(quadrangulate(input, normals, paper));
  std::printf(
      "cubesphere_4_tri centres, distance from the sphere / angle to its normal: fitted "
      "%.3e / %.3e, paper %.3e / %.3e\n",
      fitted_distance, fitted_angle, paper_distance, paper_angle);
  EXPECT_LT(fitted_distance, 0.1 * paper_distance);
  EXPECT_LT(fitted_distance, 1e-3);
  EXPECT_LT(fitted_angle, paper_angle);
}

}  // namespace
}  // namespace meshspline::coons
