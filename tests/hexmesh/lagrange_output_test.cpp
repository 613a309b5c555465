// The Lagrange hex writers: the .msh read back through the Gmsh API (its own reference nodes
// of the element type), VTK's point numbering against its documented order-2 table and the
// legacy file read back token by token.
#include <gmsh.h>
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "hexmesh/curved_hex_mesh.hpp"
#include "hexmesh/gmsh_io.hpp"
#include "hexmesh/lagrange_sampling.hpp"
#include "hexmesh/vtk_lagrange.hpp"
#include "meshspline/error.hpp"

namespace meshspline::hexmesh {
namespace {

const std::string kData = MESHSPLINE_TEST_DATA "/hex/";

struct Ball {
  HexMesh mesh;
  CurvedHexMesh curved;
};

Ball curved_ball() {
  HexMesh mesh = read_hex_mesh(kData + "ball.msh");
  HexBoundary boundary = extract_boundary(mesh);
  const std::vector<Eigen::Vector3d> normals =
      radial_normals(boundary.surface, Eigen::Vector3d::Zero());
  CurvedHexMesh curved = curve_hex_mesh(mesh, std::move(boundary), normals);
  return {std::move(mesh), std::move(curved)};
}

std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "meshspline_hexmesh_tests";
  std::filesystem::create_directories(dir);
  return dir / name;
}

TEST(GmshWriter, NodesOfEveryElementAreTheMapAtGmshsReferencePoints) {
  const Ball ball = curved_ball();
  for (int order : {2, 3}) {
    const LagrangeHexMesh lagrange = sample_lagrange(ball.mesh, ball.curved.elements, order);
    const std::filesystem::path path = scratch("ball" + std::to_string(order) + ".msh");
    write_gmsh_hex(path, lagrange);

    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::open(path.string());
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> tags, nodes;
    gmsh::model::mesh::getElements(types, tags, nodes, 3);
    ASSERT_EQ(types.size(), 1u);
    EXPECT_EQ(types[0], order == 2 ? 12 : 92);  // MSH_HEX_27, MSH_HEX_64
    ASSERT_EQ(tags[0].size(), 135u);
    std::string name;
    int dim = 0, element_order = 0, count = 0, primary = 0;
    std::vector<double> reference;
    gmsh::model::mesh::getElementProperties(types[0], name, dim, element_order, count, reference,
                                            primary);
    ASSERT_EQ(count, (order + 1) * (order + 1) * (order + 1));
    if (order == 2) {
      // Gmsh's documented 27-node hexahedron: node 8 on edge 0-1, 9 on edge 0-3, 20 the centre
      // of face 0-3-2-1, 26 the centre (reference cube [-1, 1]^3).
      EXPECT_EQ(std::vector<double>(reference.begin() + 24, reference.begin() + 30),
                (std::vector<double>{0, -1, -1, -1, 0, -1}));
      EXPECT_EQ(std::vector<double>(reference.begin() + 60, reference.begin() + 63),
                (std::vector<double>{0, 0, -1}));
      EXPECT_EQ(std::vector<double>(reference.begin() + 78, reference.begin() + 81),
                (std::vector<double>{0, 0, 0}));
    }
    double worst = 0;
    for (std::size_t e = 0; e < tags[0].size(); ++e) {
      for (int n = 0; n < count; ++n) {
        std::vector<double> x, parametric;
        gmsh::model::mesh::getNode(
            nodes[0][e * static_cast<std::size_t>(count) + static_cast<std::size_t>(n)], x,
            parametric);
        const Eigen::Vector3d ref(reference[3 * n], reference[3 * n + 1], reference[3 * n + 2]);
        const Eigen::Vector3d expected =
            evaluate(ball.curved.elements[e], (ref + Eigen::Vector3d::Ones()) / 2).position;
        worst = std::max(worst, (Eigen::Vector3d(x[0], x[1], x[2]) - expected).norm());
      }
    }
    gmsh::finalize();
    EXPECT_LT(worst, 1e-14) << "order " << order;
  }
}

TEST(VtkLagrange, Order2NumberingIsVtksDocumentedOne) {
  // (i, j, k) of VTK_LAGRANGE_HEXAHEDRON points 0..26 at order 2: vertices, edges 0-1, 1-2,
  // 3-2, 0-3, 4-5, 5-6, 7-6, 4-7, 0-4, 1-5, 2-6, 3-7, faces x = 0, x = 1, y = 0, y = 1, z = 0,
  // z = 1, body.
  const int ijk[27][3] = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}, {0, 0, 2}, {2, 0, 2},
                          {2, 2, 2}, {0, 2, 2}, {1, 0, 0}, {2, 1, 0}, {1, 2, 0}, {0, 1, 0},
                          {1, 0, 2}, {2, 1, 2}, {1, 2, 2}, {0, 1, 2}, {0, 0, 1}, {2, 0, 1},
                          {2, 2, 1}, {0, 2, 1}, {0, 1, 1}, {2, 1, 1}, {1, 0, 1}, {1, 2, 1},
                          {1, 1, 0}, {1, 1, 2}, {1, 1, 1}};
  const std::vector<std::size_t> points = vtk_lagrange_hex_points(2);
  ASSERT_EQ(points.size(), 27u);
  for (int n = 0; n < 27; ++n) {
    EXPECT_EQ(points[static_cast<std::size_t>(n)],
              lattice_index(2, ijk[n][0], ijk[n][1], ijk[n][2]))
        << n;
  }
  for (int order : {1, 3, 4}) {
    const std::vector<std::size_t> p = vtk_lagrange_hex_points(order);
    EXPECT_EQ(std::set<std::size_t>(p.begin(), p.end()).size(), p.size());
    EXPECT_EQ(p[2], lattice_index(order, order, order, 0));
  }
}

TEST(VtkLagrange, LegacyFileHoldsTheMapAtVtksPoints) {
  const Ball ball = curved_ball();
  const LagrangeHexMesh lagrange = sample_lagrange(ball.mesh, ball.curved.elements, 2);
  const std::filesystem::path path = scratch("ball.vtk");
  write_vtk_lagrange_hex(path, lagrange);
  std::ifstream in(path);
  std::string line, word;
  for (int i = 0; i < 4; ++i) std::getline(in, line);
  EXPECT_EQ(line, "DATASET UNSTRUCTURED_GRID");
  std::size_t count = 0;
  in >> word >> count >> line;
  ASSERT_EQ(count, lagrange.nodes.size());
  std::vector<Eigen::Vector3d> points(count);
  for (Eigen::Vector3d& x : points) in >> x.x() >> x.y() >> x.z();
  std::size_t cells = 0, size = 0;
  in >> word >> cells >> size;
  ASSERT_EQ(cells, 135u);
  EXPECT_EQ(size, 135u * 28);
  const std::vector<std::size_t> vtk = vtk_lagrange_hex_points(2);
  double worst = 0;
  for (std::size_t e = 0; e < cells; ++e) {
    std::size_t n = 0;
    in >> n;
    ASSERT_EQ(n, 27u);
    for (std::size_t k = 0; k < n; ++k) {
      std::size_t id = 0;
      in >> id;
      const std::size_t l = vtk[k];
      const Eigen::Vector3d ref(static_cast<double>(l % 3), static_cast<double>((l / 3) % 3),
                                static_cast<double>(l / 9));
      worst = std::max(worst,
                       (points[id] - evaluate(ball.curved.elements[e], ref / 2).position).norm());
    }
  }
  EXPECT_LT(worst, 1e-14);
  in >> word >> cells;
  EXPECT_EQ(word, "CELL_TYPES");
  for (std::size_t e = 0; e < cells; ++e) {
    int type = 0;
    in >> type;
    EXPECT_EQ(type, kVtkLagrangeHexahedron);
  }
  EXPECT_THROW(write_vtk_lagrange_hex(scratch("ball.txt"), lagrange), InputError);
}

}  // namespace
}  // namespace meshspline::hexmesh
