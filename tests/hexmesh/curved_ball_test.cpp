// Seed 001 Sec. 3.3 on the cube-sphere ball of tests/data/hex (scripts/test_meshes/hex_meshes.py,
// boundary nodes on the unit sphere): the curved mesh's boundary nodes lie on the biquartic
// patches, neighbouring elements agree at shared nodes, the maps' Jacobians match finite
// differences and stay positive, and the curved boundary is closer to the sphere than the
// straight-sided one.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <iostream>

#include "hexmesh/curved_hex_mesh.hpp"
#include "hexmesh/gmsh_io.hpp"
#include "hexmesh/jacobian_quality.hpp"
#include "hexmesh/lagrange_sampling.hpp"
#include "mesh/bounding_box.hpp"
#include "meshspline/mesh_normals.hpp"

namespace meshspline::hexmesh {
namespace {

const std::string kData = MESHSPLINE_TEST_DATA "/hex/";

enum class Normals { kSphere, kEstimated };

struct Curved {
  HexMesh mesh;
  CurvedHexMesh curved;
};

Curved curve(const std::string& file, Normals normals) {
  HexMesh mesh = read_hex_mesh(kData + file);
  require_positive_corners(mesh);
  HexBoundary boundary = extract_boundary(mesh);
  const std::vector<Eigen::Vector3d> n =
      normals == Normals::kSphere ? radial_normals(boundary.surface, Eigen::Vector3d::Zero())
                                  : estimated_vertex_normals(boundary.surface);
  CurvedHexMesh curved = curve_hex_mesh(mesh, std::move(boundary), n);
  return {std::move(mesh), std::move(curved)};
}

double diagonal(const HexMesh& mesh) {
  return mesh::bounding_box_diagonal(mesh.nodes);
}

// Distance from x to the patch, by Gauss-Newton from the nearest point of a 9 x 9 grid.
double distance_to_patch(const BSplineSurface& patch, const Eigen::Vector3d& x) {
  Eigen::Vector2d uv(0.5, 0.5);
  double best = 1e300;
  for (int i = 0; i <= 8; ++i) {
    for (int j = 0; j <= 8; ++j) {
      const double d = (patch.evaluate(i / 8.0, j / 8.0) - x).norm();
      if (d < best) {
        best = d;
        uv = {i / 8.0, j / 8.0};
      }
    }
  }
  for (int step = 0; step < 30; ++step) {
    const SurfacePartials p = patch.derivatives(uv.x(), uv.y(), 1, 1);
    Eigen::Matrix<double, 3, 2> j;
    j << p(1, 0), p(0, 1);
    uv -= (j.transpose() * j).ldlt().solve(j.transpose() * (p(0, 0) - x));
    uv = uv.cwiseMax(0).cwiseMin(1);
  }
  return (patch.evaluate(uv.x(), uv.y()) - x).norm();
}

// The reference point of lattice node (i, j, k) lies on face 2 d + a.
bool on_face(int order, int face, int i, int j, int k) {
  const int c = std::array<int, 3>{i, j, k}[static_cast<std::size_t>(face / 2)];
  return c == (face % 2) * order;
}

TEST(CurvedBall, BoundaryNodesLieOnTheBiquarticPatches) {
  const Curved ball = curve("ball.msh", Normals::kSphere);
  const double d = diagonal(ball.mesh);
  for (int order : {2, 3}) {
    const LagrangeHexMesh lagrange = sample_lagrange(ball.mesh, ball.curved.elements, order);
    double worst = 0;
    int checked = 0;
    for (std::size_t f = 0; f < ball.curved.boundary.source.size(); ++f) {
      const HexFace& face = ball.curved.boundary.source[f];
      const BSplineSurface& patch = ball.curved.surface.patches.patches[f].surface;
      for (int k = 0; k <= order; ++k) {
        for (int j = 0; j <= order; ++j) {
          for (int i = 0; i <= order; ++i) {
            if (!on_face(order, face.face, i, j, k)) continue;
            const Eigen::Vector3d& x =
                lagrange.nodes[lagrange.elements[face.hex][lattice_index(order, i, j, k)]];
            worst = std::max(worst, distance_to_patch(patch, x) / d);
            ++checked;
          }
        }
      }
    }
    EXPECT_EQ(checked, 54 * (order + 1) * (order + 1));
    EXPECT_LE(worst, 1e-12) << "order " << order;
    std::cout << "order " << order << ": boundary node to patch distance <= " << worst << " D\n";
  }
}

TEST(CurvedBall, NeighboursAgreeAtSharedNodes) {
  const Curved ball = curve("ball.msh", Normals::kSphere);
  const int order = 3;
  const LagrangeHexMesh lagrange = sample_lagrange(ball.mesh, ball.curved.elements, order);
  // Nodes: 176 vertices + 2 per edge + 4 per face + 8 per hex; 432 faces (6 per hex, 54 on the
  // boundary) and 472 edges (V - E + F - H = 1).
  EXPECT_EQ(lagrange.nodes.size(), 176u + 2 * 472 + 4 * 432 + 8 * 135);
  double worst = 0;
  for (std::size_t e = 0; e < lagrange.elements.size(); ++e) {
    for (int k = 0; k <= order; ++k) {
      for (int j = 0; j <= order; ++j) {
        for (int i = 0; i <= order; ++i) {
          const Eigen::Vector3d own =
              evaluate(ball.curved.elements[e], Eigen::Vector3d(i, j, k) / order).position;
          worst = std::max(
              worst,
              (own - lagrange.nodes[lagrange.elements[e][lattice_index(order, i, j, k)]]).norm());
        }
      }
    }
  }
  EXPECT_LE(worst / diagonal(ball.mesh), 1e-14);
}

TEST(CurvedBall, JacobianMatchesFiniteDifferences) {
  const Curved ball = curve("ball.msh", Normals::kSphere);
  const double h = 1e-5;
  double worst = 0;
  for (const HexFace& face : ball.curved.boundary.source) {
    const TransfiniteHex& hex = ball.curved.elements[face.hex];
    for (const Eigen::Vector3d& x :
         {Eigen::Vector3d(0.3, 0.6, 0.45), Eigen::Vector3d(0.9, 0.2, 0.7)}) {
      const Eigen::Matrix3d jacobian = evaluate(hex, x).jacobian;
      for (int d = 0; d < 3; ++d) {
        const Eigen::Vector3d step = h * Eigen::Vector3d::Unit(d);
        const Eigen::Vector3d difference =
            (evaluate(hex, x + step).position - evaluate(hex, x - step).position) / (2 * h);
        worst = std::max(worst, (difference - jacobian.col(d)).norm() / jacobian.norm());
      }
    }
  }
  EXPECT_LT(worst, 1e-8);
}

// Largest and mean | |x| - 1 | over an n x n grid on every boundary face of the maps.
std::pair<double, double> sphere_deviation(const Curved& ball,
                                           const std::vector<TransfiniteHex>& elements) {
  const int n = 10;
  double worst = 0;
  double sum = 0;
  int count = 0;
  for (const HexFace& face : ball.curved.boundary.source) {
    const int d = face.face / 2;
    const int e1 = d == 0 ? 1 : 0;
    const int e2 = d == 2 ? 1 : 2;
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j <= n; ++j) {
        Eigen::Vector3d x;
        x(d) = face.face % 2;
        x(e1) = double(i) / n;
        x(e2) = double(j) / n;
        const double deviation = std::abs(evaluate(elements[face.hex], x).position.norm() - 1);
        worst = std::max(worst, deviation);
        sum += deviation;
        ++count;
      }
    }
  }
  return {worst, sum / count};
}

TEST(CurvedBall, CurvedBoundaryIsCloserToTheSphereThanStraight) {
  for (Normals normals : {Normals::kSphere, Normals::kEstimated}) {
    const Curved ball = curve("ball.msh", normals);
    const auto [straight_max, straight_mean] = sphere_deviation(ball, straight_hexes(ball.mesh));
    const auto [curved_max, curved_mean] = sphere_deviation(ball, ball.curved.elements);
    std::cout << (normals == Normals::kSphere ? "sphere" : "estimated")
              << " normals: | |x| - 1 | max " << curved_max << " mean " << curved_mean
              << " (straight-sided: max " << straight_max << " mean " << straight_mean << ")\n";
    EXPECT_LT(curved_max, straight_max);
    EXPECT_LT(curved_mean, straight_mean);
    if (normals == Normals::kSphere) {
      EXPECT_LT(curved_max, 0.1 * straight_max);
    }
  }
}

TEST(CurvedBall, JacobiansArePositive) {
  for (Normals normals : {Normals::kSphere, Normals::kEstimated}) {
    const Curved ball = curve("ball.msh", normals);
    const JacobianReport curved = check_jacobians(ball.curved.elements, 2);
    const JacobianReport straight = check_jacobians(straight_hexes(ball.mesh), 2);
    EXPECT_EQ(curved.samples, 135 * 54);
    EXPECT_TRUE(curved.nonpositive.empty());
    EXPECT_GT(curved.worst.scaled, 0);
    std::cout << "min scaled Jacobian " << curved.worst.scaled << " (element "
              << curved.worst.element << "), straight-sided " << straight.worst.scaled << "\n";
    // The hexes with a boundary face, where the curving acts.
    std::vector<TransfiniteHex> outer;
    std::vector<TransfiniteHex> outer_straight;
    const std::vector<TransfiniteHex> all_straight = straight_hexes(ball.mesh);
    for (const HexFace& face : ball.curved.boundary.source) {
      outer.push_back(ball.curved.elements[face.hex]);
      outer_straight.push_back(all_straight[face.hex]);
    }
    const double outer_curved = check_jacobians(outer, 2).worst.scaled;
    EXPECT_GT(outer_curved, 0);
    std::cout << "  hexes with a boundary face: curved " << outer_curved << ", straight-sided "
              << check_jacobians(outer_straight, 2).worst.scaled << "\n";
  }
}

// The cylinder's rims are sharp: a G1 surface with one normal per vertex rounds them, the
// side's and the cap's edge tangents at a rim vertex both become orthogonal to the rim normal
// and collinear, so det J = 0 at the rim vertices and < 0 near them. The check must find
// exactly that: inverted samples only in hexes with a vertex on a rim.
TEST(CurvedCylinder, SharpRimsInvertTheHexesAtTheRims) {
  const Curved cylinder = curve("cylinder.msh", Normals::kEstimated);
  const JacobianReport report = check_jacobians(cylinder.curved.elements, 2);
  std::cout << "cylinder: " << cylinder.mesh.hexes.size() << " hexes, "
            << cylinder.curved.boundary.surface.num_faces() << " boundary quads, "
            << report.nonpositive.size() << " of " << report.samples
            << " samples with det J <= 0, min scaled Jacobian " << report.worst.scaled << "\n";
  EXPECT_FALSE(report.nonpositive.empty());
  const auto on_rim = [](const Eigen::Vector3d& x) {
    return std::abs(x.head<2>().norm() - 1) < 1e-12 &&
           (std::abs(x.z()) < 1e-12 || std::abs(x.z() - 2) < 1e-12);
  };
  for (const JacobianSample& s : report.nonpositive) {
    bool touches_rim = false;
    for (int node : cylinder.mesh.hexes[s.element])
      touches_rim |= on_rim(cylinder.mesh.nodes[static_cast<std::size_t>(node)]);
    EXPECT_TRUE(touches_rim) << "element " << s.element;
  }
  const JacobianReport straight = check_jacobians(straight_hexes(cylinder.mesh), 2);
  EXPECT_TRUE(straight.nonpositive.empty());
}

}  // namespace
}  // namespace meshspline::hexmesh
