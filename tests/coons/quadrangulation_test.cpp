// Sec. 5.1-5.2 on corpus meshes: every face ends a quad, each input k-gon (k != 4) becomes k
// quads or more, provenance and normals of the input vertices are kept, added vertices lie near
// the sampled surface, and quad meshes come back unchanged.
#include "coons/quadrangulation.hpp"

#include "coons/cap_flips.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numbers>
#include <random>

#include <Eigen/Geometry>

#include "mesh/vector_area.hpp"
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

// Whether the input has the triangle (a, b, c) as a face, starting at any corner.
bool has_triangle(const PolyMesh& mesh, VertexId a, VertexId b, VertexId c) {
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const std::vector<HalfedgeId> hs = mesh.face_halfedges(FaceId(f));
    if (hs.size() != 3) continue;
    for (std::size_t k = 0; k < 3; ++k) {
      if (mesh.tail(hs[k]) == a && mesh.tail(hs[(k + 1) % 3]) == b &&
          mesh.tail(hs[(k + 2) % 3]) == c)
        return true;
    }
  }
  return false;
}

// A pair of triangles may be cut into four around a centre by the middles of the triangles
// beside it; its quads keep the pair's four corners as what they stand on: two triangles of the
// mesh after the caps' flips (bob_small: 500 triangles). Without keep_cut_pairs no pair is cut.
TEST(Quadrangulation, QuadsOfACutPairStandOnItsTwoTriangles) {
  const PolyMesh input(
      read_polygon_soup(std::string(MESHSPLINE_TEST_DATA) + "/../../corpus/real/bob_small.ply"));
  const PolyMesh flipped = flip_caps(input).mesh;
  for (const bool keep : {true, false}) {
    QuadrangulationOptions options;
    options.pair_triangles = true;
    options.keep_cut_pairs = keep;
    const QuadMesh quads = quadrangulate(input, options);
    ASSERT_EQ(quads.source_corners.size(), quads.mesh.num_faces());
    int on_pairs = 0;
    for (std::size_t f = 0; f < quads.mesh.num_faces(); ++f) {
      const std::array<VertexId, 4>& c = quads.source_corners[f];
      if (!c[3].valid()) continue;
      ++on_pairs;
      EXPECT_TRUE(
          (has_triangle(flipped, c[0], c[1], c[2]) && has_triangle(flipped, c[0], c[2], c[3])) ||
          (has_triangle(flipped, c[1], c[2], c[3]) && has_triangle(flipped, c[1], c[3], c[0])))
          << "quad " << f;
      int input_corners = 0;
      for (const HalfedgeId h : quads.mesh.face_halfedges(FaceId(f))) {
        const VertexId v = quads.source_vertex[quads.mesh.tail(h).index()];
        if (!v.valid()) continue;
        ++input_corners;
        EXPECT_NE(std::find(c.begin(), c.end(), v), c.end()) << "quad " << f;
      }
      EXPECT_EQ(input_corners, 1) << "quad " << f << ": one corner of the pair, the rest added";
    }
    if (keep) {
      EXPECT_GT(on_pairs, 100);
      EXPECT_EQ(on_pairs % 4, 0);
    } else {
      EXPECT_EQ(on_pairs, 0);
    }
  }
}

// catmark_bishop's triangle 913 is a sliver (0.61 degrees at vertex 65): the middles of its
// long sides, on spanning curves, cross, and its quad at vertex 65 faced away from the normal
// there (135.9 degrees; the biquartic method refused the mesh). Its middles and centre now go on
// chords, and no quad of the mesh faces away from a normal at its corners.
TEST(Quadrangulation, QuadsOfASliverTriangleDoNotFold) {
  const PolyMesh input(read_polygon_soup(std::string(MESHSPLINE_TEST_DATA) +
                                         "/../../corpus/real-more/catmark_bishop.obj"));
  const std::vector<Eigen::Vector3d> normals = vertex_normals(input).normals;
  QuadrangulationOptions options;  // the biquartic method's
  options.centre = CentrePoint::paper;
  options.tangents.method = TangentMethod::revolution;
  options.pair_triangles = true;
  options.keep_cut_pairs = false;
  const QuadMesh quads = quadrangulate(input, normals, options);
  int on_sliver = 0;
  for (std::size_t f = 0; f < quads.mesh.num_faces(); ++f) {
    const std::vector<HalfedgeId> sides = quads.mesh.face_halfedges(FaceId(f));
    const Eigen::Vector3d area = mesh::vector_area(quads.mesh, FaceId(f));
    for (const HalfedgeId h : sides)
      EXPECT_GT(quads.normals[quads.mesh.tail(h).index()]->dot(area), 0) << "quad " << f;
    if (quads.source_face[f] != FaceId(913)) continue;
    ++on_sliver;
    for (const HalfedgeId h : sides) {
      if (quads.source_vertex[quads.mesh.tail(h).index()].valid()) continue;
      const Eigen::Vector3d p = quads.mesh.position(quads.mesh.tail(h));
      const Eigen::Vector3d a = input.position(VertexId(65)), b = input.position(VertexId(860)),
                            c = input.position(VertexId(859));
      EXPECT_NEAR((b - a).cross(c - a).normalized().dot(p - a), 0, 1e-12) << "on its plane";
    }
  }
  EXPECT_EQ(on_sliver, 3);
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

// A torus of n x m quads whose quads are each, with probability `triangles`, cut along a random
// diagonal, and whose vertices are each, with probability `straight`, moved onto the chord
// between two of its neighbours that are consecutive in one of its faces, so that corner is
// nearly straight (within 1e-3 of pi). Closed, manifold and oriented by construction.
PolyMesh random_torus(int n, int m, double triangles, double straight, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  PolygonSoup soup;
  const auto index = [&](int i, int j) {
    return VertexId(static_cast<std::size_t>(((i + n) % n) * m + (j + m) % m));
  };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      const double u = 2 * std::numbers::pi * i / n, v = 2 * std::numbers::pi * j / m;
      soup.positions.emplace_back((2 + std::cos(v)) * std::cos(u), (2 + std::cos(v)) * std::sin(u),
                                  std::sin(v));
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      const VertexId a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1),
                     d = index(i, j + 1);
      if (uniform(random) >= triangles) {
        soup.faces.push_back({a, b, c, d});
      } else if (uniform(random) < 0.5) {
        soup.faces.push_back({a, b, c});
        soup.faces.push_back({a, c, d});
      } else {
        soup.faces.push_back({a, b, d});
        soup.faces.push_back({b, c, d});
      }
    }
  }
  const PolyMesh mesh(soup);
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v) {
    if (uniform(random) >= straight) continue;
    const std::vector<HalfedgeId> out = mesh.outgoing(VertexId(v));
    const std::size_t k = std::uniform_int_distribution<std::size_t>(0, out.size() - 1)(random);
    const Eigen::Vector3d a = soup.positions[mesh.head(out[k]).index()];
    const Eigen::Vector3d b = soup.positions[mesh.head(out[(k + 1) % out.size()]).index()];
    soup.positions[v] = 0.5 * (a + b) + 1e-3 * (b - a).norm() * (a + b).normalized();
  }
  return PolyMesh(soup);
}

// Termination on any input: random quad-dominant and pure triangle tori with many nearly
// straight corners (the case where the paper's repeated 5.1-5.2 splits chase each other) end in
// a closed quad mesh with no more quads than the bound of the two stages: 4/3 of the corners
// after the T-corner splits, which are at most 2E + 2 sum(k - 3) + 6E.
TEST(Quadrangulation, TerminatesWithBoundedQuadsOnRandomMeshesWithStraightCorners) {
  for (unsigned seed = 1; seed <= 12; ++seed) {
    for (const double triangles : {0.0, 0.3, 1.0}) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", triangles " + std::to_string(triangles));
      const PolyMesh input = random_torus(12 + static_cast<int>(seed), 9, triangles, 0.15, seed);
      long excess = 0;
      for (std::size_t f = 0; f < input.num_faces(); ++f)
        excess += static_cast<long>(input.degree(FaceId(f))) - 3;
      const long edges = static_cast<long>(input.num_edges());
      const QuadMesh quads = quadrangulate(input);
      expect_quad_mesh(input, quads);
      EXPECT_LE(3 * static_cast<long>(quads.mesh.num_faces()), 4 * (8 * edges + 2 * excess));
    }
  }
}

// A vertex of valence 2 (the two halves of a cube's face share both its edges, a straight corner
// in each) is split at in both, so it has valence 4 in the quad mesh.
TEST(Quadrangulation, ValenceTwoVertexIsSplitAt) {
  const PolyMesh cube = corpus("real/catmark_cube.obj");
  PolygonSoup soup;
  soup.positions = cube.positions();
  for (std::size_t f = 1; f < cube.num_faces(); ++f) {
    std::vector<VertexId> face;
    for (const HalfedgeId h : cube.face_halfedges(FaceId(f))) face.push_back(cube.tail(h));
    soup.faces.push_back(face);
  }
  std::vector<VertexId> split;
  for (const HalfedgeId h : cube.face_halfedges(FaceId(0))) split.push_back(cube.tail(h));
  const VertexId centre(soup.positions.size());
  soup.positions.push_back(0.5 *
                           (soup.positions[split[0].index()] + soup.positions[split[2].index()]));
  soup.faces.push_back({split[0], split[1], split[2], centre});
  soup.faces.push_back({split[2], split[3], split[0], centre});
  const PolyMesh input(soup);
  ASSERT_EQ(input.valence(VertexId(centre.index())), 2u);
  ASSERT_TRUE(needs_quadrangulation(input, vertex_normals(input).normals));
  const QuadMesh quads = quadrangulate(input);
  expect_quad_mesh(input, quads);
  for (std::size_t v = 0; v < quads.mesh.num_vertices(); ++v) {
    if (quads.source_vertex[v] == VertexId(centre.index())) {
      EXPECT_EQ(quads.mesh.valence(VertexId(v)), 4u);
    }
  }
}

}  // namespace
}  // namespace meshspline::coons
