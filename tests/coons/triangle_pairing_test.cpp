#include "coons/triangle_pairing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "meshspline/mesh_soup.hpp"

namespace meshspline::coons {
namespace {

PolygonSoup corpus(const std::string& name) {
  return read_polygon_soup(std::string(MESHSPLINE_TEST_DATA) + "/corpus/" + name);
}

std::vector<int> sorted_corners(const PolyMesh& mesh, FaceId f) {
  std::vector<int> corners;
  for (const HalfedgeId h : mesh.face_halfedges(f)) corners.push_back(mesh.tail(h).value);
  std::sort(corners.begin(), corners.end());
  return corners;
}

// Each quad of a quad mesh split along a diagonal: the pairing gives every quad back, with its
// provenance (one of its two triangles, the input edges it keeps).
TEST(TrianglePairing, AQuadMeshSplitAlongDiagonalsGetsItsQuadsBack) {
  const PolyMesh quads(corpus("generated/torus_10x8.obj"));
  const PolyMesh triangles(corpus("generated/torus_10x8_tri.obj"));
  ASSERT_EQ(triangles.num_faces(), 2 * quads.num_faces());
  std::set<std::vector<int>> expected;
  for (std::size_t f = 0; f < quads.num_faces(); ++f)
    expected.insert(sorted_corners(quads, FaceId(f)));

  const PairedMesh paired = pair_triangles(triangles);
  ASSERT_EQ(paired.mesh.num_faces(), quads.num_faces());
  ASSERT_EQ(paired.source_face.size(), paired.mesh.num_faces());
  ASSERT_EQ(paired.source_edge.size(), paired.mesh.num_edges());
  for (std::size_t f = 0; f < paired.mesh.num_faces(); ++f) {
    const std::vector<int> corners = sorted_corners(paired.mesh, FaceId(f));
    EXPECT_TRUE(expected.contains(corners)) << f;
    for (const int v : sorted_corners(triangles, paired.source_face[f]))
      EXPECT_TRUE(std::binary_search(corners.begin(), corners.end(), v)) << f;
  }
  for (std::size_t e = 0; e < paired.mesh.num_edges(); ++e) {
    const HalfedgeId h = paired.mesh.halfedge(EdgeId(e));
    const HalfedgeId input = triangles.halfedge(paired.source_edge[e]);
    EXPECT_EQ(std::minmax(paired.mesh.tail(h).value, paired.mesh.head(h).value),
              std::minmax(triangles.tail(input).value, triangles.head(input).value));
  }
}

// The cube with its faces split along a diagonal pairs within its faces only: across a cube edge
// the triangles' normals are 90 degrees apart. A tetrahedron keeps its triangles (109 degrees).
TEST(TrianglePairing, TrianglesAcrossAFoldAreNotPaired) {
  PolygonSoup cube = corpus("generated/cube.obj");
  cube.normals.clear();
  cube.corner_normals.clear();
  std::vector<std::vector<VertexId>> split;
  for (const std::vector<VertexId>& f : cube.faces) {
    split.push_back({f[0], f[1], f[2]});
    split.push_back({f[0], f[2], f[3]});
  }
  cube.faces = split;
  const PairedMesh paired = pair_triangles(PolyMesh(cube));
  EXPECT_EQ(paired.mesh.num_faces(), 6u);

  PolygonSoup tetrahedron;
  tetrahedron.positions = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  tetrahedron.faces = {{VertexId(0), VertexId(1), VertexId(2)},
                       {VertexId(0), VertexId(3), VertexId(1)},
                       {VertexId(0), VertexId(2), VertexId(3)},
                       {VertexId(1), VertexId(3), VertexId(2)}};
  EXPECT_EQ(pair_triangles(PolyMesh(tetrahedron)).mesh.num_faces(), 4u);
}

}  // namespace
}  // namespace meshspline::coons
