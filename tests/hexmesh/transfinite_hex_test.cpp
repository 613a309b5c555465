// The Gordon-Hall map of transfinite_hex.hpp against closed forms: a trilinear hex, and a map
// the Boolean sum reproduces exactly (each component linear in one coordinate), with its
// faces as exact Bezier patches and its edges as exact cubic Hermite curves.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "hexmesh/jacobian_quality.hpp"
#include "hexmesh/lagrange_sampling.hpp"
#include "hexmesh/transfinite_hex.hpp"
#include "spline/bezier_surface.hpp"

namespace meshspline::hexmesh {
namespace {

// f = (x + 0.1 y^2 z, y + 0.2 x^3 z, z + 0.15 x^2 y) + a shear: (I - P_1)(I - P_2)(I - P_3) f
// vanishes because every component is linear in one of x, y, z.
Eigen::Vector3d f(const Eigen::Vector3d& p) {
  const double x = p.x(), y = p.y(), z = p.z();
  return Eigen::Vector3d(x + 0.1 * y * y * z + 0.3 * y, y + 0.2 * x * x * x * z,
                         z + 0.15 * x * x * y);
}

Eigen::Matrix3d grad_f(const Eigen::Vector3d& p) {
  const double x = p.x(), y = p.y(), z = p.z();
  Eigen::Matrix3d j;
  j << 1, 0.2 * y * z + 0.3, 0.1 * y * y,   //
      0.6 * x * x * z, 1, 0.2 * x * x * x,  //
      0.3 * x * y, 0.15 * x * x, 1;
  return j;
}

Eigen::Vector3d point_of_corner(int c) {
  return Eigen::Vector3d(c & 1, (c >> 1) & 1, (c >> 2) & 1);
}

// Bernstein basis of degree 3 at t.
Eigen::Vector4d bernstein3(double t) {
  const double s = 1 - t;
  return {s * s * s, 3 * s * s * t, 3 * s * t * t, t * t * t};
}

// The (3, 3) Bezier patch equal to f on face 2 d + a, in (s, t) = the other coordinates, by
// interpolation at a 4 x 4 grid (f has degree <= 3 in each of them there).
BSplineSurface exact_face(int face) {
  const int d = face / 2;
  const int e1 = d == 0 ? 1 : 0;
  const int e2 = d == 2 ? 1 : 2;
  const double grid[4] = {0, 0.3, 0.7, 1};
  Eigen::Matrix<double, 16, 16> basis;
  Eigen::Matrix<double, 16, 3> values;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      Eigen::Vector3d p;
      p(d) = face % 2;
      p(e1) = grid[i];
      p(e2) = grid[j];
      const Eigen::Vector4d bu = bernstein3(grid[i]);
      const Eigen::Vector4d bv = bernstein3(grid[j]);
      for (int k = 0; k < 4; ++k) {
        for (int l = 0; l < 4; ++l) basis(4 * i + j, 4 * k + l) = bu(k) * bv(l);
      }
      values.row(4 * i + j) = f(p).transpose();
    }
  }
  const Eigen::Matrix<double, 16, 3> control = basis.partialPivLu().solve(values);
  std::vector<Eigen::Vector3d> points;
  for (int k = 0; k < 16; ++k) points.push_back(control.row(k).transpose());
  return spline::to_bspline(spline::BezierSurface(3, 3, points));
}

TransfiniteHex exact_hex() {
  TransfiniteHex hex;
  for (int c = 0; c < 8; ++c) hex.corners[static_cast<std::size_t>(c)] = f(point_of_corner(c));
  for (int d = 0; d < 3; ++d) {
    for (int c = 0; c < 8; ++c) {
      if ((c >> d) & 1) continue;
      const Eigen::Vector3d p0 = point_of_corner(c);
      const Eigen::Vector3d p1 = point_of_corner(c | (1 << d));
      hex.edges[static_cast<std::size_t>(edge_index(d, c))] = {f(p0), grad_f(p0).col(d), f(p1),
                                                               grad_f(p1).col(d)};
    }
  }
  Eigen::Matrix<double, 2, 3> identity;
  identity << 1, 0, 0, 0, 1, 0;
  for (int face = 0; face < 6; ++face) {
    hex.faces[static_cast<std::size_t>(face)] = FacePatch{exact_face(face), identity};
  }
  return hex;
}

TEST(TransfiniteHex, ReproducesAMapLinearInOneCoordinatePerComponent) {
  const TransfiniteHex hex = exact_hex();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(0, 1);
  double position_error = 0;
  double jacobian_error = 0;
  for (int n = 0; n < 200; ++n) {
    const Eigen::Vector3d x(uniform(rng), uniform(rng), uniform(rng));
    const MapJet jet = evaluate(hex, x);
    position_error = std::max(position_error, (jet.position - f(x)).norm());
    jacobian_error = std::max(jacobian_error, (jet.jacobian - grad_f(x)).norm());
  }
  EXPECT_LT(position_error, 1e-13);
  EXPECT_LT(jacobian_error, 1e-12);
}

TEST(TransfiniteHex, CoonsFacesGiveTheTrilinearMapOfStraightEdges) {
  std::array<Eigen::Vector3d, 8> corners;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  for (int c = 0; c < 8; ++c) {
    corners[static_cast<std::size_t>(c)] =
        point_of_corner(c) + Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng));
  }
  const TransfiniteHex hex = straight_hex(corners);
  std::uniform_real_distribution<double> uniform(0, 1);
  for (int n = 0; n < 50; ++n) {
    const Eigen::Vector3d x(uniform(rng), uniform(rng), uniform(rng));
    Eigen::Vector3d trilinear = Eigen::Vector3d::Zero();
    Eigen::Matrix3d jacobian = Eigen::Matrix3d::Zero();
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d b = point_of_corner(c);
      Eigen::Vector3d w, dw;
      for (int k = 0; k < 3; ++k) {
        w(k) = b(k) == 1 ? x(k) : 1 - x(k);
        dw(k) = b(k) == 1 ? 1 : -1;
      }
      trilinear += w.prod() * corners[static_cast<std::size_t>(c)];
      jacobian.col(0) += dw(0) * w(1) * w(2) * corners[static_cast<std::size_t>(c)];
      jacobian.col(1) += w(0) * dw(1) * w(2) * corners[static_cast<std::size_t>(c)];
      jacobian.col(2) += w(0) * w(1) * dw(2) * corners[static_cast<std::size_t>(c)];
    }
    const MapJet jet = evaluate(hex, x);
    EXPECT_LT((jet.position - trilinear).norm(), 1e-14);
    EXPECT_LT((jet.jacobian - jacobian).norm(), 1e-13);
  }
}

TEST(JacobianQuality, UnitCubeHasScaledJacobianOneAndMirroredCubeIsFlagged) {
  std::array<Eigen::Vector3d, 8> corners;
  for (int c = 0; c < 8; ++c) corners[static_cast<std::size_t>(c)] = 2 * point_of_corner(c);
  const std::vector<TransfiniteHex> cube = {straight_hex(corners)};
  const JacobianReport good = check_jacobians(cube, 2);
  EXPECT_EQ(good.samples, 2 * 27);
  EXPECT_NEAR(good.worst.scaled, 1, 1e-15);
  EXPECT_NEAR(good.worst.determinant, 8, 1e-14);
  EXPECT_TRUE(good.nonpositive.empty());

  for (Eigen::Vector3d& x : corners) x.x() = -x.x();
  const std::vector<TransfiniteHex> mirrored = {straight_hex(corners)};
  const JacobianReport bad = check_jacobians(mirrored, 2);
  EXPECT_EQ(bad.nonpositive.size(), 54u);
  EXPECT_NEAR(bad.worst.scaled, -1, 1e-15);
}

// f has degree <= 3 in each coordinate, so its order-3 Lagrange interpolant is f itself and
// has the exact map's Jacobians; at order 2 it does not.
TEST(JacobianQuality, LagrangeInterpolantOfOrderThreeHasTheMapsJacobian) {
  const std::vector<TransfiniteHex> hexes = {exact_hex()};
  HexMesh mesh;
  mesh.nodes.resize(8);
  for (int c = 0; c < 8; ++c)
    mesh.nodes[static_cast<std::size_t>(kHexCorner[static_cast<std::size_t>(c)])] =
        f(point_of_corner(c));
  mesh.hexes = {{0, 1, 2, 3, 4, 5, 6, 7}};
  const JacobianReport exact = check_jacobians(hexes, 3);
  const JacobianReport cubic = check_jacobians(sample_lagrange(mesh, hexes, 3));
  EXPECT_EQ(cubic.samples, exact.samples);
  EXPECT_NEAR(cubic.worst.scaled, exact.worst.scaled, 1e-13);
  EXPECT_NEAR(cubic.worst.determinant, exact.worst.determinant, 1e-13);
  EXPECT_EQ(cubic.worst.reference, exact.worst.reference);
  const Eigen::Vector3d& x = exact.worst.reference;
  EXPECT_NEAR(exact.worst.determinant, grad_f(x).determinant(), 1e-13);
  const JacobianReport quadratic = check_jacobians(sample_lagrange(mesh, hexes, 2));
  EXPECT_GT(std::abs(quadratic.worst.determinant - check_jacobians(hexes, 2).worst.determinant),
            1e-6);
}

TEST(JacobianQuality, GaussLegendrePointsAreTheLegendreRoots) {
  // P_3 roots on [-1, 1]: 0, +-sqrt(3/5); P_4: +-sqrt(3/7 -+ 2/7 sqrt(6/5)).
  const std::vector<double> three = gauss_legendre_points(3);
  ASSERT_EQ(three.size(), 3u);
  EXPECT_NEAR(three[0], (1 - std::sqrt(0.6)) / 2, 1e-15);
  EXPECT_NEAR(three[1], 0.5, 1e-15);
  EXPECT_NEAR(three[2], (1 + std::sqrt(0.6)) / 2, 1e-15);
  const std::vector<double> four = gauss_legendre_points(4);
  EXPECT_NEAR(four[0], (1 - std::sqrt(3.0 / 7 + 2.0 / 7 * std::sqrt(1.2))) / 2, 1e-15);
  EXPECT_NEAR(four[1], (1 - std::sqrt(3.0 / 7 - 2.0 / 7 * std::sqrt(1.2))) / 2, 1e-15);
}

}  // namespace
}  // namespace meshspline::hexmesh
