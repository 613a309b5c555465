#include <gtest/gtest.h>

#include "mesh_test_data.hpp"
#include "meshspline/mesh_report.hpp"

namespace meshspline {
namespace {

MeshReport report_of(const char* bad_file) {
  return validate(read_polygon_soup(test::bad(bad_file)));
}

TEST(Validate, NonManifoldEdge) {
  const MeshReport r = report_of("nonmanifold_edge.obj");
  EXPECT_FALSE(r.manifold);
  EXPECT_FALSE(r.genus.has_value());
  ASSERT_EQ(r.nonmanifold_edges.size(), 1u);
  EXPECT_EQ(r.nonmanifold_edges[0].a, VertexId(0));
  EXPECT_EQ(r.nonmanifold_edges[0].b, VertexId(1));
  EXPECT_EQ(r.nonmanifold_edges[0].faces, (std::vector<FaceId>{FaceId(0), FaceId(1), FaceId(2)}));
  EXPECT_EQ(r.edges, 7u);
}

TEST(Validate, InconsistentOrientation) {
  const MeshReport r = report_of("inconsistent_orientation.obj");
  EXPECT_TRUE(r.manifold);
  EXPECT_FALSE(r.oriented);
  EXPECT_TRUE(r.orientable);
  ASSERT_EQ(r.orientation_conflicts.size(), 1u);
  EXPECT_EQ(r.orientation_conflicts[0].a, VertexId(0));
  EXPECT_EQ(r.orientation_conflicts[0].b, VertexId(1));
  EXPECT_EQ(r.orientation_conflicts[0].first, FaceId(0));
  EXPECT_EQ(r.orientation_conflicts[0].second, FaceId(1));
}

TEST(Validate, DuplicateVertices) {
  const MeshReport r = report_of("duplicate_vertices.obj");
  ASSERT_EQ(r.duplicate_vertices.size(), 1u);
  EXPECT_EQ(r.duplicate_vertices[0].vertex, VertexId(4));
  EXPECT_EQ(r.duplicate_vertices[0].same_as, VertexId(1));
  EXPECT_EQ(r.boundary_edges, 6u);  // the cut 2-3 / 5-3 counts twice
}

TEST(Validate, DegenerateFaces) {
  const MeshReport r = report_of("degenerate_faces.obj");
  ASSERT_EQ(r.degenerate_faces.size(), 2u);
  EXPECT_EQ(r.degenerate_faces[0].face, FaceId(2));
  EXPECT_EQ(r.degenerate_faces[0].reason, Degeneracy::kZeroArea);
  EXPECT_EQ(r.degenerate_faces[1].face, FaceId(3));
  EXPECT_EQ(r.degenerate_faces[1].reason, Degeneracy::kRepeatedVertex);
  EXPECT_EQ(r.connected_components, 3u);
}

TEST(Validate, NonManifoldVertex) {
  const MeshReport r = report_of("nonmanifold_vertex.obj");
  EXPECT_TRUE(r.nonmanifold_edges.empty());
  EXPECT_EQ(r.nonmanifold_vertices, std::vector<VertexId>{VertexId(0)});
  EXPECT_FALSE(r.manifold);
  EXPECT_EQ(r.boundary_loops, 1u);  // the two triangle outlines share vertex 0
}

// A strip of four quads whose ends are glued with a half twist: a Moebius band.
TEST(Validate, MoebiusBandIsNotOrientable) {
  PolygonSoup soup;
  for (int i = 0; i < 4; ++i) {
    soup.positions.emplace_back(i, 0, 0);
    soup.positions.emplace_back(i, 1, 0);
  }
  auto quad = [&](int a, int b, int c, int d) {
    soup.faces.push_back({VertexId(a), VertexId(b), VertexId(c), VertexId(d)});
  };
  quad(0, 2, 3, 1);
  quad(2, 4, 5, 3);
  quad(4, 6, 7, 5);
  quad(6, 1, 0, 7);  // last rung glued to the first one upside down
  const MeshReport r = validate(soup);
  EXPECT_TRUE(r.manifold);
  EXPECT_FALSE(r.orientable);
  EXPECT_FALSE(r.oriented);
  EXPECT_EQ(r.boundary_loops, 1u);  // a Moebius band has one boundary curve
  EXPECT_EQ(r.euler, 0);
}

TEST(Validate, DuplicateToleranceIsRelativeToTheDiagonal) {
  PolygonSoup soup;
  const double d = std::sqrt(2.0) * 1000.0;  // diagonal of the square below
  soup.positions = {{0, 0, 0},
                    {1000, 0, 0},
                    {1000, 1000, 0},
                    {0, 1000, 0},
                    {1000 + 0.5 * kDuplicateVertexRelTolerance * d, 0, 0},
                    {1000, 1000 + 2 * kDuplicateVertexRelTolerance * d, 0}};
  soup.faces = {{VertexId(0), VertexId(1), VertexId(3)},
                {VertexId(4), VertexId(2), VertexId(3)},
                {VertexId(5), VertexId(3), VertexId(4)}};
  const MeshReport r = validate(soup);
  ASSERT_EQ(r.duplicate_vertices.size(), 1u);
  EXPECT_EQ(r.duplicate_vertices[0].vertex, VertexId(4));
  EXPECT_EQ(r.duplicate_vertices[0].same_as, VertexId(1));
}

TEST(Validate, FileNormalAgreement) {
  const MeshReport r = validate(read_polygon_soup(test::corpus("generated/cubesphere_4.obj")));
  ASSERT_TRUE(r.file_normals.has_value());
  EXPECT_EQ(r.file_normals->vertices_with_normals, 98u);
  EXPECT_EQ(r.file_normals->disagreeing_vertices, 0u);
}

// tet.obj is flat shaded: each corner carries its face's normal. On a regular tetrahedron a
// face normal makes acos(1/3) with the mean of the three at a vertex (the file's normals have
// four decimals, hence the tolerance).
TEST(Validate, FlatShadedTetCornersDisagree) {
  const MeshReport r = validate(read_polygon_soup(test::corpus("real/tet.obj")));
  ASSERT_TRUE(r.file_normals.has_value());
  EXPECT_EQ(r.file_normals->disagreeing_vertices, 4u);
  EXPECT_NEAR(r.file_normals->max_angle_degrees, std::acos(1.0 / 3.0) * 180.0 / M_PI, 0.02);
}

// A dart (inside angle 270 degrees at its third corner), a bow-tie (its sides from the second
// and the fourth corner cross) and a square, each alone in the plane z = 0.
TEST(Validate, ReflexCornersOfConcaveAndTwistedFaces) {
  PolygonSoup soup;
  soup.positions = {{0, 0, 0}, {2, 0, 0}, {0.5, 0.5, 0}, {0, 2, 0},  // dart
                    {0, 0, 0}, {3, 0, 0}, {0, 1, 0},     {1, 2, 0},  // bow-tie
                    {0, 0, 0}, {1, 0, 0}, {1, 1, 0},     {0, 1, 0}};
  for (std::size_t f = 0; f < 3; ++f)
    soup.faces.push_back(
        {VertexId(4 * f), VertexId(4 * f + 1), VertexId(4 * f + 2), VertexId(4 * f + 3)});
  const MeshReport r = validate(soup);
  ASSERT_EQ(r.reflex_corners.size(), 3u);
  EXPECT_EQ(r.reflex_corners[0].face, FaceId(0));
  EXPECT_EQ(r.reflex_corners[0].vertex, VertexId(2));
  EXPECT_EQ(r.reflex_corners[1].face, FaceId(1));
  EXPECT_EQ(r.reflex_corners[1].vertex, VertexId(6));
  EXPECT_EQ(r.reflex_corners[2].face, FaceId(1));
  EXPECT_EQ(r.reflex_corners[2].vertex, VertexId(7));
}

}  // namespace
}  // namespace meshspline
