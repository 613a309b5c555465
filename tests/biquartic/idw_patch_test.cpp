// The exact IDW patch (seed 001 Sec. 4.1) against independent computations: the identity map it
// must reproduce on a flat square, central differences of its positions for the analytic
// partials, the boundary data it must interpolate, and the corner limits, down to 1e-300 away.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>

#include "biquartic/idw_patch.hpp"
#include "biquartic/idw_test_quads.hpp"

namespace meshspline::biquartic {
namespace {

using test::sides;
using test::skew_quad;
using test::spherical_quad;

double angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

Eigen::Vector3d unit_normal(const IdwJet& j) {
  return j.su.cross(j.sv).normalized();
}

TEST(IdwPatch, ReproducesTheIdentityOnAFlatSquare) {
  const Eigen::Vector3d z(0, 0, 1);
  const IdwPatch patch(sides({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0),
                              Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(0, 1, 0)},
                             {z, z, z, z}));
  for (double u : {0.0, 1e-300, 0.01, 0.3, 0.5, 0.77, 1.0})
    for (double v : {0.0, 1e-300, 0.2, 0.5, 0.9, 1.0}) {
      const IdwJet j = patch.jet(u, v);
      EXPECT_LE((j.point - Eigen::Vector3d(u, v, 0)).norm(), 1e-15) << u << ' ' << v;
      EXPECT_LE((j.su - Eigen::Vector3d(1, 0, 0)).norm(), 1e-14) << u << ' ' << v;
      EXPECT_LE((j.sv - Eigen::Vector3d(0, 1, 0)).norm(), 1e-14) << u << ' ' << v;
    }
}

TEST(IdwPatch, EdgeNormalIsUnitOrthogonalAndItsDerivativeMatchesDifferences) {
  const IdwEdge e = skew_quad().east;
  for (double x : {0.0, 0.1, 0.5, 0.9, 1.0}) {
    const EdgeNormal n = edge_normal(e, x);
    EXPECT_NEAR(n.value.norm(), 1, 1e-15);
    EXPECT_LE(std::abs(n.value.dot(e.curve.derivative(x, 1))), 1e-14);
    const double h = 1e-6;  // the formulas extend beyond [0, 1]
    const Eigen::Vector3d difference =
        (edge_normal(e, x + h).value - edge_normal(e, x - h).value) / (2 * h);
    EXPECT_LE((n.derivative - difference).norm(), 1e-6 * (1 + n.derivative.norm())) << x;
  }
  EXPECT_LE((edge_normal(e, 0).value - e.n0).norm(), 1e-15);
  EXPECT_LE((edge_normal(e, 1).value - e.n1).norm(), 1e-15);
}

TEST(IdwPatch, PartialsMatchCentralDifferences) {
  for (const IdwSides& s : {spherical_quad(), skew_quad()}) {
    const IdwPatch patch(s);
    double worst = 0;
    for (double u : {0.013, 0.1, 0.31, 0.5, 0.62, 0.9, 0.987})
      for (double v : {0.011, 0.2, 0.45, 0.5, 0.71, 0.93, 0.99}) {
        const IdwJet j = patch.jet(u, v);
        const double h = 1e-6;
        const Eigen::Vector3d du = (patch.position(u + h, v) - patch.position(u - h, v)) / (2 * h);
        const Eigen::Vector3d dv = (patch.position(u, v + h) - patch.position(u, v - h)) / (2 * h);
        worst =
            std::max({worst, (j.su - du).norm() / j.su.norm(), (j.sv - dv).norm() / j.sv.norm()});
      }
    EXPECT_LE(worst, 1e-7);
  }
}

TEST(IdwPatch, InterpolatesTheCurvesAndTheirNormalsAlongTheSides) {
  const IdwSides s = skew_quad();
  const IdwPatch patch(s);
  for (double t : {0.0, 0.2, 0.5, 0.8, 1.0}) {
    struct Case {
      IdwJet jet;
      const IdwEdge& edge;
    };
    for (const Case& c : {Case{patch.jet(t, 0), s.south}, Case{patch.jet(1, t), s.east},
                          Case{patch.jet(t, 1), s.north}, Case{patch.jet(0, t), s.west}}) {
      EXPECT_LE((c.jet.point - c.edge.curve.position(t)).norm(), 1e-15);
      EXPECT_LE(angle(unit_normal(c.jet), edge_normal(c.edge, t).value), 1e-14) << t;
    }
  }
  // The tangent along a side is the curve's, the cross-boundary derivative N x X' (at the
  // corners it is the other side's tangent instead).
  for (double t : {1e-9, 0.2, 0.5, 0.8, 1 - 1e-9}) {
    const IdwJet south = patch.jet(t, 0);
    EXPECT_LE((south.su - s.south.curve.derivative(t, 1)).norm(), 1e-14);
    EXPECT_LE(
        (south.sv - edge_normal(s.south, t).value.cross(s.south.curve.derivative(t, 1))).norm(),
        1e-14);
  }
  // Approaching a side: the partials tend to the side's (the weights' derivatives vanish).
  const IdwJet near = patch.jet(0.4, 1e-7), on = patch.jet(0.4, 0);
  EXPECT_LE((near.su - on.su).norm(), 1e-5);
  EXPECT_LE((near.sv - on.sv).norm(), 1e-5);
}

TEST(IdwPatch, CornersAreFiniteAndTheLimitsOfTheirRays) {
  const IdwSides s = skew_quad();
  const IdwPatch patch(s);
  const IdwJet corner = patch.jet(0, 0);
  EXPECT_EQ(corner.point, s.south.curve.p0);
  EXPECT_EQ(corner.su, s.south.curve.t0);
  EXPECT_EQ(corner.sv, s.west.curve.t0);
  EXPECT_EQ(patch.jet(1, 1).point, s.east.curve.p1);
  EXPECT_EQ(patch.jet(1, 0).su, s.south.curve.t1);
  EXPECT_EQ(patch.jet(0, 1).sv, s.west.curve.t1);
  // Along a ray u = r cos(a), v = r sin(a) the partials tend to a limit that depends on a;
  // at r = 1e-300 they must equal central differences of positions at r = 1e-6.
  for (double a : {0.05, 0.3, std::numbers::pi / 4, 1.2, 1.5}) {
    const double c = std::cos(a), sn = std::sin(a);
    const IdwJet tiny = patch.jet(1e-300 * c, 1e-300 * sn);
    ASSERT_TRUE(tiny.point.allFinite() && tiny.su.allFinite() && tiny.sv.allFinite()) << a;
    EXPECT_LE((tiny.point - s.south.curve.p0).norm(), 1e-299);
    const double r = 1e-6, h = 1e-9;
    const Eigen::Vector3d du =
        (patch.position(r * c + h, r * sn) - patch.position(r * c - h, r * sn)) / (2 * h);
    const Eigen::Vector3d dv =
        (patch.position(r * c, r * sn + h) - patch.position(r * c, r * sn - h)) / (2 * h);
    EXPECT_LE((tiny.su - du).norm(), 1e-5 * du.norm()) << a;
    EXPECT_LE((tiny.sv - dv).norm(), 1e-5 * dv.norm()) << a;
    // Every partial lies in the tangent plane of the corner: the normal there is n0.
    EXPECT_LE(angle(unit_normal(tiny), s.south.n0), 1e-12) << a;
  }
  // Subnormal distances, and one coordinate exactly on a side.
  const double denormal = std::numeric_limits<double>::denorm_min();
  for (const auto& [u, v] :
       {std::pair{denormal, 0.5}, std::pair{0.5, denormal}, std::pair{denormal, denormal},
        std::pair{0.0, 1e-300}, std::pair{1e-300, 0.0}}) {
    const IdwJet j = patch.jet(u, v);
    EXPECT_TRUE(j.point.allFinite() && j.su.allFinite() && j.sv.allFinite()) << u << ' ' << v;
  }
  // The other corners, as close as doubles get to 1.
  const double below_one = std::nextafter(1.0, 0.0);
  for (const auto& [u, v] : {std::pair{below_one, below_one}, std::pair{below_one, 1e-300},
                             std::pair{1e-300, below_one}}) {
    const IdwJet j = patch.jet(u, v);
    EXPECT_TRUE(j.su.allFinite() && j.sv.allFinite() && j.su.cross(j.sv).norm() > 0);
  }
  EXPECT_THROW(patch.jet(-1e-12, 0.5), std::out_of_range);
  EXPECT_THROW(patch.jet(0.5, std::nan("")), std::out_of_range);
}

}  // namespace
}  // namespace meshspline::biquartic
