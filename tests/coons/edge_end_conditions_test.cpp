#include "coons/edge_end_conditions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>

#include "coons/g2_vertex_condition.hpp"
#include "coons/polynomial_germ.hpp"

namespace meshspline::coons {
namespace {

using Eigen::Vector3d;

// Exact derivatives at the vertex (u = 1, s = 1 - u) of the curves along edge i of the germ:
// I from P_i(s, 0); R, G from d/dt, d2/dt2 of P_i; L, F from d/ds, d2/ds2 of P_{i-1}(0, s).
struct EdgeTruth {
  VectorEndJet spanning, lower, upper, lower_second, upper_second;
};

EdgeTruth edge_truth(const testing::PolynomialGerm& germ, int i) {
  const int n = germ.valence;
  const auto upper_patch = germ.patch(i), lower_patch = germ.patch((i + n - 1) % n);
  EdgeTruth t{undetermined_vector_jet(), undetermined_vector_jet(), undetermined_vector_jet(),
              undetermined_vector_jet(), undetermined_vector_jet()};
  for (int m = 0; m <= 4; ++m) {
    const double sign = m % 2 ? -1.0 : 1.0;
    t.spanning[m] = sign * testing::PolynomialGerm::partial(upper_patch, m, 0);
    if (m <= 3) {
      t.upper[m] = sign * testing::PolynomialGerm::partial(upper_patch, m, 1);
      t.lower[m] = sign * testing::PolynomialGerm::partial(lower_patch, 1, m);
    }
    if (m <= 2) {
      t.upper_second[m] = sign * testing::PolynomialGerm::partial(upper_patch, m, 2);
      t.lower_second[m] = sign * testing::PolynomialGerm::partial(lower_patch, 2, m);
    }
  }
  return t;
}

double coordinate(const Vector3d& w, const Vector3d& axis) {
  return w.dot(axis) / axis.squaredNorm();
}

// Stage-2 inputs the curves would give if they came from the germ: I''' and, with T''(1) normal
// (the paper's choice), p'' q'' r'' s'' from the tangential parts of L'' and R''.
void set_partial_twist_inputs(const EdgeTruth& t, EdgeEnd& e) {
  e.spanning[3] = t.spanning[3];
  const Vector3d &along = e.spanning[1], &across = e.normal_cross[0];
  const Vector3d lower = t.lower[2] - 2 * e.p[1] * e.spanning[2] - e.p[0] * e.spanning[3] -
                         2 * e.q[1] * e.normal_cross[1];
  const Vector3d upper = t.upper[2] - 2 * e.r[1] * e.spanning[2] - e.r[0] * e.spanning[3] -
                         2 * e.s[1] * e.normal_cross[1];
  e.p[2] = coordinate(lower, along);
  e.q[2] = coordinate(lower, across);
  e.r[2] = coordinate(upper, along);
  e.s[2] = coordinate(upper, across);
}

// Stage-3 inputs: I'''', T''' normal with T staying in the tangent plane of the germ along the
// edge ((T . m)''' = 0, m = L x I'), and a'' b'' c'' d'' from the tangential parts of F'', G''.
void set_total_twist_inputs(const EdgeTruth& t, const Vector3d& normal, EdgeEnd& e) {
  e.spanning[4] = t.spanning[4];
  VectorEndJet m = undetermined_vector_jet();
  const int binomial[4][4] = {{1, 0, 0, 0}, {1, 1, 0, 0}, {1, 2, 1, 0}, {1, 3, 3, 1}};
  for (int k = 0; k <= 3; ++k) {
    m[k].setZero();
    for (int l = 0; l <= k; ++l) m[k] += binomial[k][l] * t.lower[l].cross(t.spanning[k - l + 1]);
  }
  const double value = -(3 * e.normal_cross[2].dot(m[1]) + 3 * e.normal_cross[1].dot(m[2]) +
                         e.normal_cross[0].dot(m[3]));
  e.normal_cross[3] = value / m[0].dot(normal) * normal;
  EdgeEnd partial = e;
  partial.second_normal_cross[2].setZero();
  partial.a[2] = partial.b[2] = partial.c[2] = partial.d[2] = 0.0;
  const Vector3d lower = t.lower_second[2] - lower_second_cross_derivative(partial)[2];
  const Vector3d upper = t.upper_second[2] - upper_second_cross_derivative(partial)[2];
  e.a[2] = coordinate(lower, e.spanning[1]);
  e.b[2] = coordinate(lower, e.normal_cross[0]);
  e.c[2] = coordinate(upper, e.spanning[1]);
  e.d[2] = coordinate(upper, e.normal_cross[0]);
}

struct Configuration {
  int valence;
  bool regular;
  int partial_twist_rank;  // rank of the 6.5 normal system (sympy: sec6_compatibility.py)
};

const Configuration kConfigurations[] = {
    {3, false, 5},  {3, true, 5},  {4, false, 8},  {4, true, 6},   {5, false, 10}, {5, true, 10},
    {6, false, 12}, {6, true, 11}, {7, false, 14}, {8, false, 16}, {8, true, 16}};

double max_difference(const VectorEndJet& a, const VectorEndJet& b, int order) {
  double d = 0.0;
  for (int k = 0; k <= order; ++k) d = std::max(d, (a[k] - b[k]).norm());
  return d;
}

// Sec. 6.1-6.4 from the exact jets of a smooth surface reproduce its cross-boundary derivatives
// L, L', R, R', F, G at the vertex, and T(1), T'(1) lie in (and move with) its tangent plane.
TEST(EdgeEndConditions, FirstOrderStageReproducesTheSurface) {
  for (const Configuration& config : kConfigurations) {
    const testing::PolynomialGerm germ{config.valence, config.regular};
    const VertexJets jets = germ.jets();
    ASSERT_LT(g2_vertex_residual(jets), 1e-14);
    const std::vector<EdgeEnd> ends = first_order_end_conditions(jets);
    const int n = config.valence;
    double worst = 0.0;
    for (int i = 0; i < n; ++i) {
      const EdgeTruth t = edge_truth(germ, i);
      const EdgeEnd& e = ends[i];
      worst = std::max({worst, max_difference(lower_cross_derivative(e), t.lower, 1),
                        max_difference(upper_cross_derivative(e), t.upper, 1),
                        (lower_second_cross_derivative(e)[0] - t.lower_second[0]).norm(),
                        (upper_second_cross_derivative(e)[0] - t.upper_second[0]).norm(),
                        max_difference(e.spanning, t.spanning, 2), corner_mismatch(ends, i, 2)});
      // Tangent plane along the edge: (T . m)' = 0 with m = L x I'.
      const Vector3d m0 = t.lower[0].cross(t.spanning[1]);
      const Vector3d m1 = t.lower[1].cross(t.spanning[1]) + t.lower[0].cross(t.spanning[2]);
      worst = std::max(worst, std::abs(e.normal_cross[1].dot(m0) + e.normal_cross[0].dot(m1)));
      // Appendix B: both sides of 6.3 give the same T'(1) . N.
      const int k = (i + n - 1) % n;
      const double from_lower = -(jets.twists[k].dot(jets.normal) +
                                  e.p[0] * jets.second_derivatives[i].dot(jets.normal)) /
                                e.q[0];
      const double from_upper = -(jets.twists[i].dot(jets.normal) +
                                  e.r[0] * jets.second_derivatives[i].dot(jets.normal)) /
                                e.s[0];
      worst = std::max({worst, std::abs(from_lower - e.normal_cross[1].dot(jets.normal)),
                        std::abs(from_upper - e.normal_cross[1].dot(jets.normal))});
    }
    std::printf("valence %d %s: first-order stage max error %.3e\n", n,
                config.regular ? "regular" : "irregular", worst);
    EXPECT_LT(worst, 1e-13);
  }
}

// Sec. 6.5 and 6.6 with the far-end derivatives a smooth surface gives: the systems are solvable
// (residual at rounding level) even where singular, every corner is compatible through the total
// twist, and where the 6.5 system is regular its solution reproduces the surface's R'', L'', F',
// G'. The ranks are the paper's disputed claim: 6.6 has rank n-1 always.
TEST(EdgeEndConditions, TwistStagesAreCompatibleOnASmoothSurface) {
  for (const Configuration& config : kConfigurations) {
    const testing::PolynomialGerm germ{config.valence, config.regular};
    const VertexJets jets = germ.jets();
    const int n = config.valence;
    std::vector<EdgeEnd> ends = first_order_end_conditions(jets);
    std::vector<EdgeTruth> truth;
    for (int i = 0; i < n; ++i) {
      truth.push_back(edge_truth(germ, i));
      set_partial_twist_inputs(truth[i], ends[i]);
    }
    const CompatibilitySolution partial = partial_twist_compatibility(jets, ends);
    EXPECT_EQ(partial.rank, config.partial_twist_rank) << "valence " << n;
    EXPECT_EQ(partial.unknowns, 2 * n);
    EXPECT_LT(partial.residual, 1e-12);
    double mismatch = 0.0, reproduction = 0.0;
    for (int i = 0; i < n; ++i) {
      mismatch = std::max(mismatch, corner_mismatch(partial.ends, i, 3));
      const EdgeEnd& e = partial.ends[i];
      reproduction =
          std::max({reproduction, max_difference(lower_cross_derivative(e), truth[i].lower, 2),
                    max_difference(upper_cross_derivative(e), truth[i].upper, 2),
                    max_difference(lower_second_cross_derivative(e), truth[i].lower_second, 1),
                    max_difference(upper_second_cross_derivative(e), truth[i].upper_second, 1)});
    }
    EXPECT_LT(mismatch, 1e-12) << "valence " << n;
    if (partial.rank == partial.unknowns) {
      EXPECT_LT(reproduction, 1e-11) << "valence " << n;
    }
    std::printf(
        "valence %d %s: 6.5 rank %d/%d residual %.2e, corner mismatch to order 3 %.2e, "
        "surface reproduction %.2e\n",
        n, config.regular ? "regular" : "irregular", partial.rank, partial.unknowns,
        partial.residual, mismatch, reproduction);

    // Stage 3 from the surface. Where 6.5 is singular its minimum-norm T'' is not the
    // surface's, so these inputs are not all the surface's and I''' has to move.
    std::vector<EdgeEnd> stage3 = partial.ends;
    for (int i = 0; i < n; ++i) set_total_twist_inputs(truth[i], jets.normal, stage3[i]);
    if (partial.rank == partial.unknowns) {
      const CompatibilitySolution direct = total_twist_compatibility(jets, stage3);
      EXPECT_EQ(direct.rank, n - 1);
      EXPECT_LT(direct.residual, 1e-11) << "valence " << n;
      EXPECT_LT(direct.correction, 1e-11) << "valence " << n;
    }
    const CompatibilitySolution total = twist_compatibility(jets, stage3);
    EXPECT_EQ(total.rank, n - 1);
    EXPECT_LT(total.residual, 1e-11);
    if (partial.rank == partial.unknowns) {
      EXPECT_LT(total.correction, 1e-11) << "valence " << n;
    }
    double total_mismatch = 0.0;
    for (int i = 0; i < n; ++i) {
      total_mismatch = std::max(total_mismatch, corner_mismatch(total.ends, i, 4));
    }
    EXPECT_LT(total_mismatch, 1e-11) << "valence " << n;
    std::printf(
        "valence %d %s: 6.6 rank %d/%d residual %.2e, correction %.2e, corner mismatch to "
        "order 4 %.2e\n",
        n, config.regular ? "regular" : "irregular", total.rank, total.unknowns, total.residual,
        total.correction, total_mismatch);
  }
}

// What the paper's pipeline feeds these systems instead: far-end derivatives of independently
// built curves (here random). The 6.5 system is solvable for any such data, even where singular.
// The 6.6 system is not (residual of total_twist_compatibility alone); twist_compatibility moves
// the normal parts of the proposed I''', I'''' and T''' (and a''..d'') to make every corner
// compatible through the total twist.
// Arbitrary proposals for the data the far end of each edge would supply (third and fourth
// derivatives of I, third of T, second of p..d): the compatibility solve must cope with any.
void replace_far_end_proposals(std::vector<EdgeEnd>& ends, std::mt19937& random) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const auto random_vector = [&] { return Vector3d(unit(random), unit(random), unit(random)); };
  for (EdgeEnd& e : ends) {
    e.spanning[3] = random_vector();
    e.spanning[4] = random_vector();
    e.normal_cross[3] = random_vector();
    for (ScalarEndJet* f : {&e.p, &e.q, &e.r, &e.s, &e.a, &e.b, &e.c, &e.d}) (*f)[2] = unit(random);
  }
}

TEST(EdgeEndConditions, ArbitraryFarEndDataAreMadeCompatible) {
  std::mt19937 random(17);
  for (const Configuration& config : kConfigurations) {
    const testing::PolynomialGerm germ{config.valence, config.regular};
    const VertexJets jets = germ.jets();
    std::vector<EdgeEnd> ends = first_order_end_conditions(jets);
    replace_far_end_proposals(ends, random);
    const CompatibilitySolution partial = partial_twist_compatibility(jets, ends);
    EXPECT_LT(partial.residual, 1e-12);
    const CompatibilitySolution uncorrected = total_twist_compatibility(jets, partial.ends);
    const CompatibilitySolution total = twist_compatibility(jets, ends);
    double mismatch = 0.0;
    for (int i = 0; i < config.valence; ++i) {
      mismatch = std::max(mismatch, corner_mismatch(total.ends, i, 4));
      // Only the normal parts of the proposed I''', I'''' and T''' move.
      for (const auto& [after, before] :
           {std::pair(total.ends[i].spanning[3], ends[i].spanning[3]),
            std::pair(total.ends[i].spanning[4], ends[i].spanning[4]),
            std::pair(total.ends[i].normal_cross[3], ends[i].normal_cross[3])}) {
        EXPECT_LT((after - before).cross(jets.normal).norm(),
                  1e-14 * (1.0 + (after - before).norm()));
      }
    }
    std::printf(
        "valence %d %s, random far-end data: 6.5 residual %.2e (rank %d/%d); 6.6 alone "
        "residual %.2e; corrected: correction %.2e, corner mismatch to order 4 %.2e\n",
        config.valence, config.regular ? "regular" : "irregular", partial.residual, partial.rank,
        partial.unknowns, uncorrected.residual, total.correction, mismatch);
    EXPECT_EQ(total.rank, config.valence - 1);
    EXPECT_GT(uncorrected.residual, 1e-3);
    EXPECT_LT(total.residual, 1e-10);
    EXPECT_LT(mismatch, 1e-10);
  }
}

// Stars with collinear opposite tangents (a sheared grid vertex, or the middle vertex of a split
// edge, both common in quad meshes) make the 6.5 normal system singular (rank 2n-2); with only one
// collinear pair it is also inconsistent for arbitrary far-end data. twist_compatibility restores
// solvability through the proposals.
TEST(EdgeEndConditions, CollinearOppositeTangentsAreMadeCompatible) {
  std::mt19937 random(23);
  struct Star {
    double first, second;  // sector angles (first, pi - first, second, pi - second), degrees
    bool consistent;       // 6.5 solvable without correction
  };
  for (const Star star :
       {Star{122.0, 122.0, true}, Star{100.0, 100.0, true}, Star{148.5, 148.5, true},
        Star{122.0, 100.0, false}, Star{95.0, 60.0, false}}) {
    const double a = star.first * std::numbers::pi / 180.0;
    const double b = star.second * std::numbers::pi / 180.0;
    const testing::PolynomialGerm germ{
        4, false, {a, std::numbers::pi - a, b, std::numbers::pi - b}};
    const VertexJets jets = germ.jets();
    std::vector<EdgeEnd> ends = first_order_end_conditions(jets);
    replace_far_end_proposals(ends, random);
    const CompatibilitySolution partial = partial_twist_compatibility(jets, ends);
    const CompatibilitySolution total = twist_compatibility(jets, ends);
    double mismatch = 0.0;
    for (int i = 0; i < 4; ++i) mismatch = std::max(mismatch, corner_mismatch(total.ends, i, 4));
    std::printf(
        "sector angles %.1f/%.1f/%.1f/%.1f, random far-end data: 6.5 rank %d/8 residual "
        "%.2e; corrected: correction %.2e, corner mismatch to order 4 %.2e\n",
        star.first, 180.0 - star.first, star.second, 180.0 - star.second, partial.rank,
        partial.residual, total.correction, mismatch);
    EXPECT_EQ(partial.rank, 6);
    if (star.consistent) {
      EXPECT_LT(partial.residual, 1e-12);
    } else {
      EXPECT_GT(partial.residual, 1e-3);
    }
    EXPECT_LT(total.residual, 1e-10);
    EXPECT_LT(mismatch, 1e-10);
  }
}

// twist_solvability's closed-form Jacobian against central differences of its own conditions,
// over the normal parts of every proposed I''', I'''' and T''' (random far-end data, every
// configuration; the regular valence 3, 4 and 6 stars have 6.5 solvability rows too). The
// conditions are affine in those normal parts, so a central difference has no truncation
// error, whatever the step: what is left is the rounding of the two evaluations, a few ulps of
// the largest quantity they combine (of the size of 1 + the largest condition or Jacobian
// entry, times 1 + h for the perturbed proposal) divided by h. The tolerance is 64 such ulps / h;
// the same comparison at a step of 1 checks the affinity.
TEST(EdgeEndConditions, SolvabilityJacobianEqualsCentralDifferences) {
  std::mt19937 random(31);
  constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
  for (const Configuration& config : kConfigurations) {
    const testing::PolynomialGerm germ{config.valence, config.regular};
    const VertexJets jets = germ.jets();
    std::vector<EdgeEnd> ends = first_order_end_conditions(jets);
    replace_far_end_proposals(ends, random);
    const int n = config.valence;
    const TwistSolvability at = twist_solvability(jets, ends);
    ASSERT_EQ(at.jacobian.cols(), 3 * n);
    ASSERT_EQ(at.jacobian.rows(), at.conditions.size());
    EXPECT_EQ(at.conditions.size(), 2 * n - config.partial_twist_rank + 1);
    const auto proposal = [n](std::vector<EdgeEnd>& e, int k) -> Vector3d& {
      if (k < n) return e[k].spanning[3];
      if (k < 2 * n) return e[k - n].spanning[4];
      return e[k - 2 * n].normal_cross[3];
    };
    const double scale = 1.0 + std::max(at.conditions.lpNorm<Eigen::Infinity>(),
                                        at.jacobian.lpNorm<Eigen::Infinity>());
    for (const double h : {1e-3, 1.0}) {
      double worst = 0.0;
      for (int k = 0; k < 3 * n; ++k) {
        std::vector<EdgeEnd> plus = ends, minus = ends;
        proposal(plus, k) += h * jets.normal;
        proposal(minus, k) -= h * jets.normal;
        const Eigen::VectorXd difference =
            (twist_solvability(jets, plus).conditions - twist_solvability(jets, minus).conditions) /
            (2.0 * h);
        worst = std::max(worst, (difference - at.jacobian.col(k)).lpNorm<Eigen::Infinity>());
      }
      const double tolerance = 64.0 * kEpsilon * scale * (1.0 + h) / h;
      std::printf(
          "valence %d %s: %ld solvability conditions, largest Jacobian entry %.2f; central "
          "difference, h = %g: largest deviation %.2e (tolerance %.2e)\n",
          n, config.regular ? "regular" : "irregular", static_cast<long>(at.conditions.size()),
          at.jacobian.lpNorm<Eigen::Infinity>(), h, worst, tolerance);
      EXPECT_LE(worst, tolerance);
    }
    EXPECT_GT(at.jacobian.lpNorm<Eigen::Infinity>(), 0.1);
  }
}

// On the unit sphere (outward normal, second fundamental form -I) the spanning curve along a great
// circle with angle phi(u) has, at u = 1, I' = phi' t, I'' = phi'' t - phi'^2 N and
// I'''.N = -3 phi' phi'' (t the unit tangent): its normal curvature is -1 everywhere, so the
// proposal of constant normal curvature is exact, speed changes included.
TEST(EdgeEndConditions, ThirdDerivativeProposalIsExactOnGreatCircles) {
  const Eigen::Vector3d normal = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  const Eigen::Vector3d e1 = (Eigen::Vector3d(1, 0, 0) - normal.x() * normal).normalized();
  const Eigen::Vector3d e2 = normal.cross(e1);
  const int n = 5;
  VertexJets jets{normal, normal, {}, {}, {}};
  std::vector<double> speed, acceleration;
  std::vector<Eigen::Vector3d> direction;
  for (int i = 0; i < n; ++i) {
    const double theta = 2.0 * std::numbers::pi * (i + 0.2 * std::sin(1.7 * i)) / n;
    direction.push_back(std::cos(theta) * e1 + std::sin(theta) * e2);
    speed.push_back(0.3 + 0.05 * i);
    acceleration.push_back(0.2 - 0.15 * i);
    // V_i = -I'(1): the curve arrives at the vertex from direction_i.
    jets.tangents.push_back(speed[i] * direction[i]);
    jets.second_derivatives.push_back(-acceleration[i] * direction[i] -
                                      speed[i] * speed[i] * normal);
  }
  for (int i = 0; i < n; ++i)
    jets.twists.push_back(-jets.tangents[i].dot(jets.tangents[(i + 1) % n]) * normal);
  ASSERT_LT(g2_vertex_residual(jets), 1e-14);
  std::vector<EdgeEnd> ends = first_order_end_conditions(jets);
  const Eigen::Vector3d proposal(0.7, -1.1, 2.3);
  const Eigen::Vector3d tangential_proposal = proposal - proposal.dot(normal) * normal;
  for (EdgeEnd& end : ends) end.spanning[3] = proposal;
  propose_spanning_third_derivatives(jets, ends);
  for (int i = 0; i < n; ++i) {
    // The curve arrives along t = -direction_i: phi' = speed, phi'' = acceleration.
    EXPECT_NEAR(ends[i].spanning[3].dot(normal), -3.0 * speed[i] * acceleration[i], 1e-14) << i;
    const Eigen::Vector3d& third = ends[i].spanning[3];
    EXPECT_LT((third - third.dot(normal) * normal - tangential_proposal).norm(), 1e-15)
        << "the tangential part stays as proposed";
  }
}

}  // namespace
}  // namespace meshspline::coons
