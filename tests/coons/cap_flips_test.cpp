#include "coons/cap_flips.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "meshspline/mesh_soup.hpp"

namespace meshspline::coons {
namespace {

using Eigen::Vector3d;

std::vector<int> corners(const PolyMesh& mesh, FaceId f) {
  std::vector<int> result;
  for (const HalfedgeId h : mesh.face_halfedges(f)) result.push_back(mesh.tail(h).value);
  return result;
}

// The largest angle of a triangle.
double largest_angle(const PolyMesh& mesh, FaceId f) {
  const std::vector<int> c = corners(mesh, f);
  double largest = 0;
  for (int k = 0; k < 3; ++k) {
    const Vector3d& at = mesh.position(VertexId(c[k]));
    const Vector3d u = mesh.position(VertexId(c[(k + 1) % 3])) - at;
    const Vector3d w = mesh.position(VertexId(c[(k + 2) % 3])) - at;
    largest = std::max(largest, std::atan2(u.cross(w).norm(), u.dot(w)));
  }
  return largest;
}

// A flat rhombus a c b d split along its long diagonal a b (two caps of 157 degrees), between
// two more triangles above and below: the long diagonal becomes the short one c d. `drop` lowers
// d out of the plane.
PolygonSoup rhombus(double drop) {
  PolygonSoup soup;
  soup.positions = {{-1, 0, 0}, {1, 0, 0}, {0, 0.2, 0}, {0, -0.2, -drop}, {0, 1, 0}, {0, -1, 0}};
  const auto face = [](std::initializer_list<int> c) {
    std::vector<VertexId> f;
    for (const int v : c) f.emplace_back(v);
    return f;
  };
  // a = 0, b = 1, c = 2, d = 3, n = 4, s = 5.
  soup.faces = {face({0, 1, 2}), face({1, 0, 3}), face({0, 2, 4}),
                face({2, 1, 4}), face({0, 5, 3}), face({3, 5, 1})};
  return soup;
}

TEST(CapFlips, TheLongDiagonalOfAFlatRhombusIsFlipped) {
  const PolyMesh mesh(rhombus(0.0));
  const FlippedMesh flipped = flip_caps(mesh);
  EXPECT_EQ(flipped.flips, 1);
  ASSERT_EQ(flipped.mesh.num_faces(), mesh.num_faces());
  EXPECT_EQ(corners(flipped.mesh, FaceId(0)), (std::vector<int>{0, 3, 2}));
  EXPECT_EQ(corners(flipped.mesh, FaceId(1)), (std::vector<int>{1, 2, 3}));
  for (std::size_t f = 0; f < flipped.mesh.num_faces(); ++f) {
    EXPECT_EQ(flipped.source_face[f].valid(), f >= 2) << "face " << f;
  }
  ASSERT_EQ(flipped.source_edge.size(), flipped.mesh.num_edges());
  int added = 0;
  for (std::size_t e = 0; e < flipped.mesh.num_edges(); ++e) {
    const HalfedgeId h = flipped.mesh.halfedge(EdgeId(e));
    const int tail = flipped.mesh.tail(h).value, head = flipped.mesh.head(h).value;
    if (!flipped.source_edge[e].valid()) {
      ++added;
      EXPECT_EQ(std::minmax(tail, head), std::minmax(2, 3));
      continue;
    }
    const HalfedgeId input = mesh.halfedge(flipped.source_edge[e]);
    EXPECT_EQ(std::minmax(tail, head), std::minmax(mesh.tail(input).value, mesh.head(input).value));
  }
  EXPECT_EQ(added, 1);
}

// Lowered by 0.4 the two triangles meet at 63 degrees (more than kMaxFlipFold): a flip would cut
// across the crease, and the caps stay.
TEST(CapFlips, CapsAcrossACreaseStay) {
  const FlippedMesh flipped = flip_caps(PolyMesh(rhombus(0.4)));
  EXPECT_EQ(flipped.flips, 0);
  for (const FaceId f : flipped.source_face) EXPECT_TRUE(f.valid());
}

// A real triangle mesh with caps of up to 163 degrees: the flips end, keep a closed manifold
// mesh (PolyMesh would throw) with every vertex of valence 3 or more, leave the faces they do not
// change as they were, and leave fewer caps.
TEST(CapFlips, BobSmallLosesMostOfItsCaps) {
  const PolyMesh mesh(
      read_polygon_soup(std::string(MESHSPLINE_TEST_DATA) + "/../../corpus/real/bob_small.ply"));
  const FlippedMesh flipped = flip_caps(mesh);
  ASSERT_TRUE(flipped.mesh.is_closed());
  const auto caps = [](const PolyMesh& m) {
    int count = 0;
    for (std::size_t f = 0; f < m.num_faces(); ++f)
      count += largest_angle(m, FaceId(f)) >= kMinCapAngle;
    return count;
  };
  const int before = caps(mesh), after = caps(flipped.mesh);
  std::printf("bob_small: %d flips, caps %d -> %d\n", flipped.flips, before, after);
  EXPECT_GT(flipped.flips, 10);
  EXPECT_LT(after, before / 2);
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    if (!flipped.source_face[f].valid()) continue;
    EXPECT_EQ(corners(flipped.mesh, FaceId(f)), corners(mesh, flipped.source_face[f]));
  }
  for (std::size_t v = 0; v < flipped.mesh.num_vertices(); ++v)
    EXPECT_GE(flipped.mesh.valence(VertexId(v)), 3u);
}

}  // namespace
}  // namespace meshspline::coons
