#include <gtest/gtest.h>

#include "mesh_test_data.hpp"
#include "meshspline/error.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/mesh_report.hpp"

namespace meshspline {
namespace {

class HalfedgeInvariants : public ::testing::TestWithParam<const char*> {};

TEST_P(HalfedgeInvariants, Hold) {
  const PolygonSoup soup = read_polygon_soup(test::corpus(GetParam()));
  const PolyMesh mesh(soup);
  const MeshReport report = validate(soup);
  ASSERT_EQ(mesh.num_vertices(), report.vertices);
  ASSERT_EQ(mesh.num_faces(), report.faces);
  ASSERT_EQ(mesh.num_edges(), report.edges);
  ASSERT_EQ(mesh.num_halfedges(), 2 * mesh.num_edges());

  std::size_t face_halfedges = 0;
  for (std::size_t i = 0; i < mesh.num_halfedges(); ++i) {
    const HalfedgeId h(i);
    EXPECT_EQ(mesh.opposite(mesh.opposite(h)), h);
    EXPECT_NE(mesh.opposite(h), h);
    EXPECT_EQ(mesh.next(mesh.prev(h)), h);
    EXPECT_EQ(mesh.prev(mesh.next(h)), h);
    EXPECT_EQ(mesh.tail(mesh.next(h)), mesh.head(h));
    EXPECT_EQ(mesh.tail(mesh.opposite(h)), mesh.head(h));
    EXPECT_EQ(mesh.face(mesh.next(h)), mesh.face(h));
    EXPECT_EQ(mesh.edge(h).index(), i / 2);
    EXPECT_FALSE(mesh.is_boundary(h) && mesh.is_boundary(mesh.opposite(h)));
    if (!mesh.is_boundary(h)) ++face_halfedges;
  }

  // Each face's cycle of next() is the soup face, corner by corner.
  std::size_t corners = 0;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const std::vector<HalfedgeId> cycle = mesh.face_halfedges(FaceId(f));
    ASSERT_EQ(cycle.size(), soup.faces[f].size());
    for (std::size_t k = 0; k < cycle.size(); ++k) {
      EXPECT_EQ(mesh.face(cycle[k]), FaceId(f));
      EXPECT_EQ(mesh.source_vertex(mesh.tail(cycle[k])), soup.faces[f][k]);
    }
    corners += cycle.size();
  }
  EXPECT_EQ(corners, face_halfedges);

  // Turning around a vertex visits every outgoing halfedge once.
  std::size_t valence_sum = 0;
  std::vector<int> visits(mesh.num_halfedges(), 0);
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v) {
    for (HalfedgeId h : mesh.outgoing(VertexId(v))) {
      EXPECT_EQ(mesh.tail(h), VertexId(v));
      ++visits[h.index()];
    }
    valence_sum += mesh.valence(VertexId(v));
    EXPECT_EQ(mesh.position(VertexId(v)), soup.positions[mesh.source_vertex(VertexId(v)).index()]);
  }
  EXPECT_EQ(valence_sum, 2 * mesh.num_edges());
  EXPECT_TRUE(std::all_of(visits.begin(), visits.end(), [](int n) { return n == 1; }));

  const std::vector<HalfedgeId> loops = mesh.boundary_loops();
  EXPECT_EQ(loops.size(), report.boundary_loops);
  EXPECT_EQ(mesh.is_closed(), report.closed);
  for (HalfedgeId h : loops) {
    EXPECT_TRUE(mesh.is_boundary(h));
    EXPECT_TRUE(mesh.is_boundary(mesh.tail(h)));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, HalfedgeInvariants,
    ::testing::Values("generated/cube.obj", "generated/cutcube.obj",
                      "generated/cubesphere_4_tri.obj", "generated/torus_10x8_tri3quads.obj",
                      "real/catmark_fvar_bound0.obj", "real/catmark_gregory_test1.obj",
                      "real/catmark_lefthanded.obj", "real/catmark_toroidal_tet.obj",
                      "real/cube_fholes.obj", "real/dodecahedron_poly.obj", "real/tet.obj"));

TEST(PolyMesh, LeavesOutUnusedVertices) {
  const PolyMesh mesh(read_polygon_soup(test::corpus("real/cube_fholes.obj")));
  EXPECT_EQ(mesh.num_vertices(), 337u);
  for (std::size_t v = 1; v < mesh.num_vertices(); ++v) {
    EXPECT_LT(mesh.source_vertex(VertexId(v - 1)), mesh.source_vertex(VertexId(v)));
  }
}

void expect_refused(const char* file, const std::string& part) {
  try {
    PolyMesh mesh(read_polygon_soup(test::bad(file)));
    ADD_FAILURE() << file << " was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(PolyMesh, RefusesWhatItCannotRepresent) {
  expect_refused("inconsistent_orientation.obj",
                 "face 0 (line 6) and face 1 (line 7) both run along edge vertex 0 (line 2) - "
                 "vertex 1 (line 3) in the same direction");
  expect_refused("nonmanifold_edge.obj",
                 "is shared by 3 faces: face 0 (line 7), face 1 (line 8), "
                 "face 2 (line 9)");
  expect_refused("nonmanifold_vertex.obj", "vertex 0 (line 2) is non-manifold");
  expect_refused("degenerate_faces.obj", "face 3 (line 16) uses vertex 8 (line 11) twice");
}

TEST(PolyMesh, RefusesTwoClosedFansAtOneVertex) {
  // Two tetrahedra sharing only vertex 0: every edge has two faces, but vertex 0 has two fans.
  PolygonSoup soup;
  soup.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
  auto tet = [&](int a, int b, int c, int d) {
    for (auto f : {std::vector<int>{a, c, b}, {a, b, d}, {a, d, c}, {b, c, d}}) {
      soup.faces.push_back({VertexId(f[0]), VertexId(f[1]), VertexId(f[2])});
    }
  };
  tet(0, 1, 2, 3);
  tet(0, 4, 5, 6);
  const MeshReport report = validate(soup);
  EXPECT_TRUE(report.closed);
  EXPECT_FALSE(report.manifold);
  ASSERT_EQ(report.nonmanifold_vertices.size(), 1u);
  EXPECT_EQ(report.nonmanifold_vertices[0], VertexId(0));
  EXPECT_THROW(PolyMesh{soup}, InputError);
}

}  // namespace
}  // namespace meshspline
