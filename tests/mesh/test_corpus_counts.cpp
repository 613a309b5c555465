// Counts of every corpus mesh. The expected numbers were computed independently of meshspline
// by a short Python script over the OBJ text (referenced vertices, faces, unique vertex pairs
// as edges, edges in one face as boundary edges, connected sets of boundary edges as loops);
// genus from chi = 2 - 2g on closed meshes, which agrees with what the meshes are said to be
// (tori genus 1, catmark_toroidal_tet genus 3).
#include <gtest/gtest.h>

#include <map>
#include <optional>

#include "mesh_test_data.hpp"
#include "meshspline/mesh_report.hpp"

namespace meshspline {
namespace {

struct Expected {
  const char* file;
  std::size_t vertices, vertices_in_file, faces, edges, boundary_edges, boundary_loops;
  long euler;
  std::optional<long> genus;
  std::map<std::size_t, std::size_t> face_sizes;
  std::size_t valence_min, valence_max;
};

class CorpusCounts : public ::testing::TestWithParam<Expected> {};

TEST_P(CorpusCounts, MatchIndependentCount) {
  const Expected& e = GetParam();
  const MeshReport r = validate(read_polygon_soup(test::corpus(e.file)));
  EXPECT_EQ(r.vertices, e.vertices);
  EXPECT_EQ(r.vertices_in_file, e.vertices_in_file);
  EXPECT_EQ(r.isolated_vertices.size(), e.vertices_in_file - e.vertices);
  EXPECT_EQ(r.faces, e.faces);
  EXPECT_EQ(r.edges, e.edges);
  EXPECT_EQ(r.boundary_edges, e.boundary_edges);
  EXPECT_EQ(r.boundary_loops, e.boundary_loops);
  EXPECT_EQ(r.closed, e.boundary_edges == 0);
  EXPECT_EQ(r.euler, e.euler);
  EXPECT_EQ(r.genus, e.genus);
  EXPECT_EQ(r.face_sizes, e.face_sizes);
  EXPECT_EQ(r.valence_min, e.valence_min);
  EXPECT_EQ(r.valence_max, e.valence_max);
  EXPECT_EQ(r.connected_components, 1u);
  EXPECT_TRUE(r.manifold);
  EXPECT_TRUE(r.oriented);
  EXPECT_TRUE(r.orientable);
  EXPECT_TRUE(r.degenerate_faces.empty());
  EXPECT_TRUE(r.duplicate_vertices.empty());
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, CorpusCounts,
    ::testing::Values(
        Expected{"generated/cube.obj", 8, 8, 6, 12, 0, 0, 2, 0, {{4, 6}}, 3, 3},
        Expected{"generated/cubesphere_1.obj", 8, 8, 6, 12, 0, 0, 2, 0, {{4, 6}}, 3, 3},
        Expected{"generated/cubesphere_2.obj", 26, 26, 24, 48, 0, 0, 2, 0, {{4, 24}}, 3, 4},
        Expected{"generated/cubesphere_4.obj", 98, 98, 96, 192, 0, 0, 2, 0, {{4, 96}}, 3, 4},
        Expected{"generated/cubesphere_4_tri.obj", 98, 98, 192, 288, 0, 0, 2, 0, {{3, 192}}, 3, 6},
        Expected{"generated/cubesphere_8.obj", 386, 386, 384, 768, 0, 0, 2, 0, {{4, 384}}, 3, 4},
        Expected{
            "generated/cutcube.obj", 10, 10, 7, 15, 0, 0, 2, 0, {{3, 1}, {4, 3}, {5, 3}}, 3, 3},
        Expected{"generated/torus_10x8.obj", 80, 80, 80, 160, 0, 0, 0, 1, {{4, 80}}, 4, 4},
        Expected{"generated/torus_10x8_tri.obj", 80, 80, 160, 240, 0, 0, 0, 1, {{3, 160}}, 6, 6},
        Expected{
            "generated/torus_10x8_tri3quads.obj", 480, 480, 480, 960, 0, 0, 0, 1, {{4, 480}}, 3, 6},
        Expected{"generated/torus_20x16.obj", 320, 320, 320, 640, 0, 0, 0, 1, {{4, 320}}, 4, 4},
        Expected{"generated/torus_6x4.obj", 24, 24, 24, 48, 0, 0, 0, 1, {{4, 24}}, 4, 4},
        Expected{"real/catmark_cube.obj", 8, 8, 6, 12, 0, 0, 2, 0, {{4, 6}}, 3, 3},
        Expected{"real/catmark_fvar_bound0.obj",
                 25,
                 25,
                 16,
                 40,
                 16,
                 1,
                 1,
                 std::nullopt,
                 {{4, 16}},
                 2,
                 4},
        Expected{
            "real/catmark_gregory_test1.obj", 10, 10, 7, 16, 4, 1, 1, std::nullopt, {{4, 7}}, 3, 4},
        Expected{"real/catmark_lefthanded.obj", 436, 436, 434, 868, 0, 0, 2, 0, {{4, 434}}, 3, 5},
        Expected{"real/catmark_toroidal_tet.obj", 20, 20, 24, 48, 0, 0, -4, 3, {{4, 24}}, 4, 6},
        Expected{"real/catmark_torus.obj", 32, 32, 32, 64, 0, 0, 0, 1, {{4, 32}}, 4, 4},
        Expected{
            "real/cube_fholes.obj", 337, 386, 320, 656, 32, 1, 1, std::nullopt, {{4, 320}}, 3, 4},
        Expected{"real/dodecahedron_poly.obj", 20, 20, 12, 30, 0, 0, 2, 0, {{5, 12}}, 3, 3},
        Expected{"real/tet.obj", 4, 4, 4, 6, 0, 0, 2, 0, {{3, 4}}, 3, 3}));

}  // namespace
}  // namespace meshspline
