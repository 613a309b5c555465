#include <gtest/gtest.h>

#include "mesh_test_data.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/mesh_repair.hpp"
#include "meshspline/mesh_report.hpp"

namespace meshspline {
namespace {

TEST(Repair, OrientsFaces) {
  const RepairResult r = repair(read_polygon_soup(test::bad("inconsistent_orientation.obj")));
  EXPECT_EQ(r.reversed_faces, 1u);
  EXPECT_EQ(r.actions.size(), 1u);
  EXPECT_TRUE(validate(r.soup).oriented);
  EXPECT_NO_THROW(PolyMesh{r.soup});
}

TEST(Repair, MergesDuplicatesAndRemovesWhatIsLeftUnused) {
  const RepairResult r = repair(read_polygon_soup(test::bad("duplicate_vertices.obj")));
  EXPECT_EQ(r.merged_vertices, 1u);
  EXPECT_EQ(r.removed_vertices, 1u);
  const MeshReport after = validate(r.soup);
  EXPECT_EQ(after.vertices, 4u);
  EXPECT_EQ(after.edges, 5u);
  EXPECT_TRUE(after.manifold);
  EXPECT_TRUE(after.duplicate_vertices.empty());
  EXPECT_EQ(after.boundary_loops, 1u);
}

TEST(Repair, DropsDegenerateFaces) {
  const RepairResult r = repair(read_polygon_soup(test::bad("degenerate_faces.obj")));
  EXPECT_EQ(r.dropped_faces, 2u);
  EXPECT_EQ(r.soup.faces.size(), 2u);
  EXPECT_EQ(r.soup.face_lines, (std::vector<std::int32_t>{13, 14}));
  EXPECT_TRUE(validate(r.soup).degenerate_faces.empty());
}

TEST(Repair, MergeToleranceIsRelativeToTheDiagonal) {
  PolygonSoup soup = read_polygon_soup(test::bad("duplicate_vertices.obj"));
  const double diagonal = validate(soup).diagonal;
  soup.positions[4].x() += 1e-6 * diagonal;
  EXPECT_EQ(repair(soup).merged_vertices, 0u);
  EXPECT_EQ(repair(soup, RepairOptions{1e-5}).merged_vertices, 1u);
}

// A face reversed by orientation keeps each corner's normal with its vertex.
TEST(Repair, ReversedFacesKeepTheirCornerNormals) {
  PolygonSoup soup = read_polygon_soup(test::corpus("generated/cube.obj"));
  std::reverse(soup.faces[2].begin(), soup.faces[2].end());
  std::reverse(soup.corner_normals[2].begin(), soup.corner_normals[2].end());
  const RepairResult r = repair(soup);
  EXPECT_EQ(r.reversed_faces, 1u);
  EXPECT_TRUE(validate(r.soup).oriented);
  for (std::size_t f = 0; f < r.soup.faces.size(); ++f) {
    for (std::size_t k = 0; k < r.soup.faces[f].size(); ++k) {
      EXPECT_EQ(r.soup.corner_normals[f][k], r.soup.faces[f][k].value);  // cube.obj: f i//i
    }
  }
}

// The sliver 8-7-9 along the cube's edge 8-7 goes, and the side face across that edge gains
// vertex 9, so the cube stays closed: 9 vertices, 8 faces, 15 edges.
TEST(Repair, FoldsAZeroAreaSliverIntoTheFaceAcrossItsLongestSide) {
  const RepairResult r = repair(read_polygon_soup(test::bad("broken_cube.obj")));
  EXPECT_EQ(r.merged_vertices, 1u);
  EXPECT_EQ(r.folded_faces, 1u);
  EXPECT_EQ(r.dropped_faces, 0u);
  EXPECT_EQ(r.removed_vertices, 1u);
  EXPECT_EQ(r.reversed_faces, 1u);
  EXPECT_EQ(r.split_vertices, 0u);
  ASSERT_EQ(r.soup.faces.size(), 8u);
  // f 5 6 7 8 of the file, counted from 0, with 9 (index 8) between 7 and 8
  EXPECT_EQ(r.soup.faces[1], (std::vector<VertexId>{VertexId(4), VertexId(5), VertexId(6),
                                                    VertexId(8), VertexId(7)}));
  const MeshReport after = validate(r.soup);
  EXPECT_EQ(after.vertices, 9u);
  EXPECT_EQ(after.edges, 15u);
  EXPECT_TRUE(after.closed && after.manifold && after.oriented);
  EXPECT_TRUE(after.degenerate_faces.empty());
  EXPECT_EQ(r.actions.front(), "merged 1 coincident vertices (within 1e-09 x diagonal)");
}

// With no face across its longest side (the side face 5 6 7 8 taken out), the sliver is dropped.
TEST(Repair, DropsAZeroAreaFaceWithNoFaceAcrossItsLongestSide) {
  PolygonSoup soup = read_polygon_soup(test::bad("broken_cube.obj"));
  soup.faces.erase(soup.faces.begin() + 1);
  soup.face_lines.erase(soup.face_lines.begin() + 1);
  const RepairResult r = repair(soup);
  EXPECT_EQ(r.folded_faces, 0u);
  EXPECT_EQ(r.dropped_faces, 1u);
  EXPECT_EQ(r.soup.faces.size(), 7u);
}

TEST(Repair, NothingToDoOnACleanMesh) {
  const RepairResult r = repair(read_polygon_soup(test::corpus("real/catmark_lefthanded.obj")));
  EXPECT_TRUE(r.actions.empty());
}

}  // namespace
}  // namespace meshspline
