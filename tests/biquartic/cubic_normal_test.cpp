// Curve net of seed 001 Sec. 3.1: Eq. 4.58 tangents, cubic normals (3.32-3.40) and the
// Appendix A limit case, against independent computations.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "biquartic/cubic_normal.hpp"
#include "biquartic/hermite_curve.hpp"

namespace meshspline::biquartic {
namespace {

double max_orthogonality(const HermiteCurve& x, const CubicNormal& n, int samples = 201) {
  double worst = 0;
  for (int i = 0; i <= samples; ++i) {
    const double t = double(i) / samples;
    const Eigen::Vector3d d = x.derivative(t, 1);
    worst = std::max(worst, std::abs(n.value(t).dot(d)) / (n.value(t).norm() * d.norm()));
  }
  return worst;
}

// int_0^1 |N'|^2 by 8-point Gauss-Legendre (exact for the quartic integrand).
double energy_by_quadrature(const CubicNormal& n) {
  const double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                       0.9602898564975363};
  const double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                       0.1012285362903763};
  double e = 0;
  for (int i = 0; i < 4; ++i)
    for (double s : {-1.0, 1.0})
      e += 0.5 * w[i] * n.derivative(0.5 + 0.5 * s * x[i], 1).squaredNorm();
  return e;
}

TEST(EndTangent, OrthogonalToNormalInPlaneWithChordLength) {
  const Eigen::Vector3d p(0.1, -0.2, 0.3), q(1.0, 0.5, 0.9);
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.4, 0.8).normalized();
  const Eigen::Vector3d t = end_tangent(p, n, q);
  EXPECT_NEAR(t.dot(n), 0, 1e-15);
  EXPECT_NEAR(t.norm(), (q - p).norm(), 1e-15);
  EXPECT_NEAR(t.dot(n.cross(q - p)), 0, 1e-15);  // in the plane of n and q - p
  EXPECT_GT(t.dot(q - p), 0);
  const Eigen::Vector3d flat =
      end_tangent(p, Eigen::Vector3d(1, 1, -1).normalized(), p + Eigen::Vector3d(1, 0, 1));
  EXPECT_NEAR((flat - Eigen::Vector3d(1, 0, 1)).norm(), 0, 1e-15);  // reduces to q - p
}

// The arc rule on circular arcs of angle theta (radius 2, centre c, in a tilted plane; normals
// radial): the edge curve's end tangents are the circle's, and |X - c|^2 - R^2 =
// R^2 x^2 (1 - x)^2 (2x - 1)^2 (1 - cos(theta/2)) (1 - cos theta)^2 / (1 + cos(theta/2))^3
// (derived in sympy from the Hermite form), so the midpoint is on the arc and the largest
// deviation, at x = 1/2 -+ 1/(2 sqrt 3), is R (sqrt(1 + that factor / 108) - 1): 2.7e-4 R on a
// quarter circle. With chord-length tangents (Eq. 4.58) the quarter circle is off by 0.043 R.
TEST(EdgeCurve, ArcTangentsFollowACircularArc) {
  const Eigen::Vector3d c(0.3, -1, 2);
  const Eigen::Vector3d e1 = Eigen::Vector3d(1, 2, 2) / 3;
  const Eigen::Vector3d e2 = Eigen::Vector3d(2, 1, -2) / 3;  // orthonormal to e1
  const double radius = 2;
  for (double theta : {0.3, 1.0, std::numbers::pi / 2, 2.0, 3.0}) {
    const Eigen::Vector3d n0 = e1, n1 = std::cos(theta) * e1 + std::sin(theta) * e2;
    const HermiteCurve x = edge_curve(c + radius * n0, n0, c + radius * n1, n1);
    const double factor = (1 - std::cos(theta / 2)) * std::pow(1 - std::cos(theta), 2) /
                          std::pow(1 + std::cos(theta / 2), 3);
    for (int i = 0; i <= 1000; ++i) {
      const double t = i / 1000.0;
      const double expected =
          radius * radius * t * t * (1 - t) * (1 - t) * (2 * t - 1) * (2 * t - 1) * factor;
      EXPECT_NEAR((x.position(t) - c).squaredNorm() - radius * radius, expected, 1e-13) << t;
    }
    EXPECT_NEAR((x.position(0.5) - c).norm(), radius, 1e-14);
    for (double t : {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)})
      EXPECT_NEAR(((x.position(t) - c).norm() - radius) / radius, std::sqrt(1 + factor / 108) - 1,
                  1e-14)
          << theta;
    // the circle's tangent directions, of length 2 |chord| / (1 + cos(theta/2))
    const Eigen::Vector3d tangent0 = e2, tangent1 = -std::sin(theta) * e1 + std::cos(theta) * e2;
    const double length = 2 * (2 * radius * std::sin(theta / 2)) / (1 + std::cos(theta / 2));
    EXPECT_NEAR((x.t0 - length * tangent0).norm(), 0, 1e-13);
    EXPECT_NEAR((x.t1 - length * tangent1).norm(), 0, 1e-13);
  }
  const Eigen::Vector3d n1 = e2;
  const HermiteCurve chord =
      edge_curve(c + radius * e1, e1, c + radius * n1, n1, TangentLength::kChord);
  double worst = 0;
  for (int i = 0; i <= 4000; ++i)
    worst = std::max(worst, std::abs((chord.position(i / 4000.0) - c).norm() - radius));
  EXPECT_NEAR(worst / radius, 0.0429, 1e-4);
}

// Parallel end tangents: the arc rule gives the chord length. Equal normals tilted against the
// edge make an S (both ends leave the chord by the same angle, to the same side); normals
// orthogonal to the edge, the straight segment.
TEST(EdgeCurve, ArcTangentsAreTheChordsWhereTheEndTangentsAreParallel) {
  const Eigen::Vector3d p0(0.2, 0, 0), p1(1.2, 0.5, 0.4);
  for (const Eigen::Vector3d& n : {Eigen::Vector3d(-0.3, 0.1, 1).normalized(),
                                   Eigen::Vector3d(0, 0, 1).cross(p1 - p0).normalized()}) {
    const HermiteCurve arc = edge_curve(p0, n, p1, n);
    EXPECT_NEAR(arc.t0.normalized().cross(arc.t1.normalized()).norm(), 0, 1e-15);
    EXPECT_NEAR(arc.t0.norm(), (p1 - p0).norm(), 1e-15);
    EXPECT_NEAR((arc.t1 - arc.t0).norm(), 0, 1e-15);
  }
  const Eigen::Vector3d up = Eigen::Vector3d(0, 0, 1).cross(p1 - p0).normalized();
  EXPECT_NEAR((edge_curve(p0, up, p1, up).t0 - (p1 - p0)).norm(), 0, 1e-15);
}

TEST(HermiteCurve, InterpolatesEndJets) {
  const HermiteCurve c{{0, 0, 0}, {1, 2, 0}, {1, 1, 1}, {0, -1, 3}};
  EXPECT_NEAR((c.position(0) - c.p0).norm(), 0, 1e-15);
  EXPECT_NEAR((c.position(1) - c.p1).norm(), 0, 1e-15);
  EXPECT_NEAR((c.derivative(0, 1) - c.t0).norm(), 0, 1e-15);
  EXPECT_NEAR((c.derivative(1, 1) - c.t1).norm(), 0, 1e-15);
  const double h = 1e-5;
  for (double t : {0.2, 0.7})
    EXPECT_NEAR(((c.position(t + h) - c.position(t - h)) / (2 * h) - c.derivative(t, 1)).norm(), 0,
                1e-9);
  const HermiteCurve r = reversed(c);
  for (double t : {0.0, 0.3, 1.0})
    EXPECT_NEAR((r.position(t) - c.position(1 - t)).norm(), 0, 1e-15);
}

struct EdgeCase {
  Eigen::Vector3d p0, n0, p1, n1;
};

std::vector<EdgeCase> random_edges() {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  std::vector<EdgeCase> cases;
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector3d p0(g(rng), g(rng), g(rng));
    const Eigen::Vector3d p1 = p0 + Eigen::Vector3d(g(rng), g(rng), g(rng));
    const Eigen::Vector3d chord = p1 - p0;
    // normals roughly orthogonal to the chord, as on a surface
    Eigen::Vector3d n0 = chord.unitOrthogonal() + 0.4 * Eigen::Vector3d(g(rng), g(rng), g(rng));
    Eigen::Vector3d n1 = chord.unitOrthogonal() + 0.4 * Eigen::Vector3d(g(rng), g(rng), g(rng));
    cases.push_back({p0, n0.normalized(), p1, n1.normalized()});
  }
  return cases;
}

TEST(MinimalCubicNormal, OrthogonalEverywhereExactEndsAndMinimal) {
  for (const EdgeCase& e : random_edges()) {
    const HermiteCurve x = edge_curve(e.p0, e.n0, e.p1, e.n1);
    const CubicNormalFit fit = minimal_cubic_normal(x, e.n0, e.n1);
    const CubicNormal& n = fit.normal;
    EXPECT_EQ(fit.rank, 4);
    EXPECT_LT(max_orthogonality(x, n), 1e-14);
    EXPECT_EQ((n.value(0) - e.n0).norm(), 0);
    EXPECT_EQ((n.value(1) - e.n1).norm(), 0);
    EXPECT_NEAR(n.energy(), energy_by_quadrature(n), 1e-13 * n.energy());
    // Minimality: move along the 2-dimensional null space of the four constraints (found
    // here independently, by SVD of the constraint Jacobian from finite differences of N . X').
    Eigen::Matrix<double, 4, 6> jac;
    const double ts[4] = {0.15, 0.4, 0.6, 0.85};
    for (int k = 0; k < 6; ++k) {
      CubicNormal m = n;
      (k < 3 ? m.a2 : m.a3)(k % 3) += 1;
      for (int r = 0; r < 4; ++r)
        jac(r, k) = (m.value(ts[r]) - n.value(ts[r])).dot(x.derivative(ts[r], 1));
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(jac, Eigen::ComputeFullV);
    for (int dir = 4; dir < 6; ++dir)
      for (double step : {-1e-3, 1e-3}) {
        CubicNormal m = n;
        m.a2 += step * svd.matrixV().col(dir).head<3>();
        m.a3 += step * svd.matrixV().col(dir).tail<3>();
        EXPECT_LT(max_orthogonality(x, m), 1e-12);
        EXPECT_GT(m.energy(), n.energy());
      }
  }
}

TEST(CubicNormal, PrescribedCrossSlopesAreMet) {
  for (const EdgeCase& e : random_edges()) {
    const HermiteCurve x = edge_curve(e.p0, e.n0, e.p1, e.n1);
    const EndCrossSlopes want{0.3, -0.7};
    const CubicNormalFit fit = cubic_normal_with_cross_slopes(x, e.n0, e.n1, want);
    EXPECT_EQ(fit.rank, 6);
    const EndCrossSlopes got = end_cross_slopes(x, fit.normal);
    EXPECT_NEAR(got.start, want.start, 1e-13);
    EXPECT_NEAR(got.end, want.end, 1e-13);
    EXPECT_LT(max_orthogonality(x, fit.normal), 1e-13);
    // reversing the edge swaps the two slopes
    const EndCrossSlopes back = end_cross_slopes(reversed(x), reversed(fit.normal));
    EXPECT_NEAR(back.start, want.end, 1e-13);
    EXPECT_NEAR(back.end, want.start, 1e-13);
  }
}

// Appendix A (Figs. 28-29): p1 = 0, p2 = (0, 1, 0), n1 = (0, 0, 1), n2 = (1, eps, 0)
// normalized. At eps = 0 both normals are orthogonal to the chord: the curve is the segment
// and two of the four constraints become dependent (rank 2). The solution must converge to
// the segment with the linear normal field (1 - x) n1 + x n2, at rate O(eps).
TEST(MinimalCubicNormal, AppendixALimitConvergesToStraightLine) {
  const Eigen::Vector3d p1(0, 0, 0), p2(0, 1, 0), n1(0, 0, 1);
  const HermiteCurve line = edge_curve(p1, n1, p2, Eigen::Vector3d(1, 0, 0));
  const CubicNormalFit limit = minimal_cubic_normal(line, n1, Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(limit.rank, 2);
  for (double t = 0; t <= 1; t += 0.125) {
    EXPECT_NEAR((line.position(t) - t * p2).norm(), 0, 1e-15);
    EXPECT_NEAR((limit.normal.value(t) - Eigen::Vector3d(t, 0, 1 - t)).norm(), 0, 1e-15);
  }
  double previous_ratio = 0;
  for (double eps = 1; eps >= 1e-6; eps /= 10) {
    const Eigen::Vector3d n2 = Eigen::Vector3d(1, eps, 0).normalized();
    const HermiteCurve x = edge_curve(p1, n1, p2, n2);
    const CubicNormalFit fit = minimal_cubic_normal(x, n1, n2);
    EXPECT_LT(max_orthogonality(x, fit.normal), 1e-13) << eps;
    double curve_gap = 0, normal_gap = 0;
    for (int i = 0; i <= 100; ++i) {
      const double t = i / 100.0;
      curve_gap = std::max(curve_gap, (x.position(t) - line.position(t)).norm());
      normal_gap = std::max(normal_gap, (fit.normal.value(t) - limit.normal.value(t)).norm());
    }
    // both gaps shrink in proportion to eps: bounded ratio, no jump near the singular limit
    EXPECT_LT(curve_gap, 0.2 * eps) << eps;
    EXPECT_LT(normal_gap, 2.0 * eps) << eps;
    if (eps < 1e-2) {
      const double ratio = normal_gap / eps;
      if (previous_ratio > 0) {
        EXPECT_NEAR(ratio, previous_ratio, 0.05 * previous_ratio) << eps;
      }
      previous_ratio = ratio;
    }
  }
}

// The slope costs against the energy's second difference: E(g) is quadratic in each end slope
// with leading coefficient cost.
TEST(CubicNormal, CrossSlopeCostsAreTheEnergyCurvature) {
  for (const EdgeCase& e : random_edges()) {
    const HermiteCurve x = edge_curve(e.p0, e.n0, e.p1, e.n1);
    const EndCrossSlopes costs = cross_slope_costs(x, e.n0, e.n1);
    const auto energy = [&](double start, double end) {
      return cubic_normal_with_cross_slopes(x, e.n0, e.n1, {start, end}).normal.energy();
    };
    const double g0 = 0.3, g1 = -0.7, h = 0.1;
    const double start =
        (energy(g0 + h, g1) - 2 * energy(g0, g1) + energy(g0 - h, g1)) / (2 * h * h);
    const double end = (energy(g0, g1 + h) - 2 * energy(g0, g1) + energy(g0, g1 - h)) / (2 * h * h);
    EXPECT_NEAR(costs.start, start, 1e-9 * start);
    EXPECT_NEAR(costs.end, end, 1e-9 * end);
  }
}

// A curve in the plane z = 0 with both normals (0, 0, 1): N . X' = 0 keeps N = (0, 0, 1), so
// no cross slope can be prescribed.
TEST(CubicNormal, CrossSlopesOfAPlanarCurveWithEqualNormalsCannotChange) {
  const Eigen::Vector3d z(0, 0, 1);
  const HermiteCurve x{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0.5, 0),
                       Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, -0.5, 0)};
  const EndCrossSlopes costs = cross_slope_costs(x, z, z);
  EXPECT_TRUE(std::isinf(costs.start));
  EXPECT_TRUE(std::isinf(costs.end));
}

}  // namespace
}  // namespace meshspline::biquartic
