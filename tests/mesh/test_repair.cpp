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

TEST(Repair, NothingToDoOnACleanMesh) {
  const RepairResult r = repair(read_polygon_soup(test::corpus("real/catmark_lefthanded.obj")));
  EXPECT_TRUE(r.actions.empty());
}

}  // namespace
}  // namespace meshspline
