// Reading hex meshes through Gmsh (.msh v4.1 and legacy VTK), the boundary surface, and the
// errors for broken input (tests/data/hex, scripts/test_meshes/hex_meshes.py).
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "hexmesh/curved_hex_mesh.hpp"
#include "hexmesh/gmsh_io.hpp"
#include "hexmesh/hex_boundary.hpp"
#include "hexmesh/hex_mesh.hpp"
#include "hexmesh/jacobian_quality.hpp"
#include "hexmesh/transfinite_hex.hpp"
#include "meshspline/error.hpp"

namespace meshspline::hexmesh {
namespace {

const std::string kData = MESHSPLINE_TEST_DATA "/hex/";

// InputError whose message contains every one of the given fragments.
template <class F>
void expect_input_error(F f, std::initializer_list<std::string> fragments) {
  try {
    f();
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    for (const std::string& fragment : fragments) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }
}

TEST(HexMeshIo, MshAndVtkGiveTheSameBall) {
  const HexMesh msh = read_hex_mesh(kData + "ball.msh");
  const HexMesh vtk = read_hex_mesh(kData + "ball.vtk");
  ASSERT_EQ(msh.nodes.size(), 176u);
  ASSERT_EQ(msh.hexes.size(), 135u);
  ASSERT_EQ(vtk.nodes.size(), msh.nodes.size());
  ASSERT_EQ(vtk.hexes.size(), msh.hexes.size());
  for (std::size_t h = 0; h < msh.hexes.size(); ++h) {
    for (std::size_t k = 0; k < 8; ++k) {
      EXPECT_EQ(msh.nodes[static_cast<std::size_t>(msh.hexes[h][k])],
                vtk.nodes[static_cast<std::size_t>(vtk.hexes[h][k])]);
    }
  }
  EXPECT_NO_THROW(require_positive_corners(msh));
}

// Volume of a closed triangulated surface by the divergence theorem: positive when the
// surface is oriented outwards.
double enclosed_volume(const PolyMesh& surface) {
  double volume = 0;
  for (std::size_t f = 0; f < surface.num_faces(); ++f) {
    const std::vector<HalfedgeId> h = surface.face_halfedges(FaceId(f));
    const Eigen::Vector3d& a = surface.position(surface.tail(h[0]));
    for (std::size_t k = 1; k + 1 < h.size(); ++k) {
      volume += a.dot(surface.position(surface.tail(h[k]))
                          .cross(surface.position(surface.tail(h[k + 1])))) /
                6;
    }
  }
  return volume;
}

TEST(HexBoundary, BallBoundaryIsClosedOutwardAndOnTheSphere) {
  const HexMesh mesh = read_hex_mesh(kData + "ball.msh");
  const HexBoundary boundary = extract_boundary(mesh);
  const PolyMesh& s = boundary.surface;
  EXPECT_EQ(s.num_faces(), 54u);
  EXPECT_TRUE(s.is_closed());
  EXPECT_EQ(static_cast<int>(s.num_vertices()) - static_cast<int>(s.num_edges()) +
                static_cast<int>(s.num_faces()),
            2);
  for (const Eigen::Vector3d& x : s.positions()) EXPECT_NEAR(x.norm(), 1, 1e-15);
  // The straight-sided hexes' volume, by 3-point Gauss quadrature of det J (exact: the
  // trilinear det J has degree 2 in each coordinate), equals the volume the surface encloses
  // (the straight boundary quads are not planar, so compare to the triangulation's within the
  // quads' twist).
  const std::vector<double> g = gauss_legendre_points(3);
  const double w[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};
  double hex_volume = 0;
  for (const TransfiniteHex& hex : straight_hexes(mesh)) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        for (int k = 0; k < 3; ++k) {
          hex_volume += w[i] * w[j] * w[k] *
                        evaluate(hex, Eigen::Vector3d(g[i], g[j], g[k])).jacobian.determinant();
        }
      }
    }
  }
  const double surface_volume = enclosed_volume(s);
  EXPECT_GT(surface_volume, 3.5);  // the sphere's 4.19, minus the chords' cut
  EXPECT_NEAR(surface_volume, hex_volume, 2e-2 * hex_volume);
  for (std::size_t v = 0; v < s.num_vertices(); ++v) {
    EXPECT_EQ(boundary.surface_vertex[s.source_vertex(VertexId(v)).index()], static_cast<int>(v));
  }
}

TEST(HexMeshIo, BrokenInputGivesClearErrors) {
  expect_input_error([] { require_positive_corners(read_hex_mesh(kData + "inverted.msh")); },
                     {"element 0 (file tag 1)", "inverted"});
  expect_input_error([] { read_hex_mesh(kData + "mixed.vtk"); },
                     {"mixed.vtk", "Tetrahedron", "only 8-node hexahedra"});
  expect_input_error([] { read_hex_mesh(kData + "truncated.msh"); }, {"truncated.msh"});
  expect_input_error([] { read_hex_mesh(kData + "no_such_file.msh"); }, {"no such file"});
  // ball.msh with one node tag of element 73 changed (scripts/mutation-fuzz: Gmsh crashed)
  expect_input_error([] { read_hex_mesh(kData + "undefined_node.msh"); },
                     {"undefined_node.msh:439: element 73 names node 99999999999999999999, "
                      "which the file does not define"});
}

TEST(HexBoundary, NonConformingMeshIsRefused) {
  // A unit cube beside two half-height boxes: the cube's face x = 1 meets two faces of the
  // boxes, so no face is shared and the boundary touches itself at the contact.
  HexMesh mesh;
  for (double x : {0.0, 1.0, 2.0}) {
    for (double y : {0.0, 0.5, 1.0}) {
      for (double z : {0.0, 1.0}) mesh.nodes.emplace_back(x, y, z);
    }
  }
  const auto node = [](int i, int j, int k) { return 6 * i + 2 * j + k; };
  const auto hex = [&](int i0, int i1, int j0, int j1) {
    return std::array<int, 8>{node(i0, j0, 0), node(i1, j0, 0), node(i1, j1, 0), node(i0, j1, 0),
                              node(i0, j0, 1), node(i1, j0, 1), node(i1, j1, 1), node(i0, j1, 1)};
  };
  mesh.hexes = {hex(0, 1, 0, 2), hex(1, 2, 0, 1), hex(1, 2, 1, 2)};
  EXPECT_NO_THROW(require_positive_corners(mesh));
  EXPECT_THROW(extract_boundary(mesh), InputError);
}

}  // namespace
}  // namespace meshspline::hexmesh
