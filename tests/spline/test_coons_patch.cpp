#include "spline/coons_patch.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "meshspline/error.hpp"
#include "spline/appendix_e.hpp"
#include "spline/coefficient_spline.hpp"
#include "spline/curve_comparison.hpp"
#include "spline/expect_input_error.hpp"
#include "spline/greville_interpolation.hpp"
#include "spline/hermite.hpp"
#include "spline/knot_insertion.hpp"
#include "spline/polynomial_blossom.hpp"
#include "spline/surface_comparison.hpp"

namespace meshspline::spline {
namespace {

using testing::expect_input_error;
using testing::partial_rounding_scale;
using testing::Polynomial;
using testing::polynomial_curve;
using testing::random_knot_vector;

double falling_factorial(int n, int k) {
  double value = 1.0;
  for (int i = 0; i < k; ++i) value *= n - i;
  return value;
}

double power(double x, int n) {
  return n <= 0 ? 1.0 : std::pow(x, n);
}

// S(u, v) = sum_{a, b <= 5} A[a][b] u^a v^b, a bi-quintic polynomial surface in R^3.
struct BiquinticSurface {
  std::array<std::array<Eigen::Vector3d, 6>, 6> a;

  Eigen::Vector3d partial(int k, int l, double u, double v) const {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int i = k; i <= 5; ++i) {
      for (int j = l; j <= 5; ++j) {
        sum += a[i][j] * falling_factorial(i, k) * power(u, i - k) * falling_factorial(j, l) *
               power(v, j - l);
      }
    }
    return sum;
  }
  // Bound of |partial(k, l)| on [0, 1]^2, the scale of relative errors.
  double scale(int k, int l) const {
    double sum = 0.0;
    for (int i = k; i <= 5; ++i) {
      for (int j = l; j <= 5; ++j) {
        sum += a[i][j].norm() * falling_factorial(i, k) * falling_factorial(j, l);
      }
    }
    return sum;
  }
  // The monomial coefficients (per coordinate) of t -> d^order S / (d other)^order along the
  // side where the other parameter equals `at`; `in_u` says whether t is u.
  std::array<Polynomial, 3> side_polynomial(bool in_u, int order, double at) const {
    std::array<Polynomial, 3> xyz;
    for (auto& p : xyz) p.assign(6, 0.0);
    for (int i = 0; i <= 5; ++i) {
      for (int j = 0; j <= 5; ++j) {
        const int along = in_u ? i : j;
        const int across = in_u ? j : i;
        if (across < order) continue;
        const double factor = falling_factorial(across, order) * power(at, across - order);
        for (int c = 0; c < 3; ++c) xyz[c][along] += a[i][j](c) * factor;
      }
    }
    return xyz;
  }
};

BiquinticSurface random_biquintic(std::mt19937& rng) {
  std::uniform_real_distribution<double> coefficient(-1.0, 1.0);
  BiquinticSurface s;
  for (auto& row : s.a) {
    for (auto& point : row) point = {coefficient(rng), coefficient(rng), coefficient(rng)};
  }
  return s;
}

// Clamped knots of degree p with the interior knots 1/3 and 2/3, each once or twice.
std::vector<double> knots_at_thirds(int p, std::mt19937& rng) {
  std::uniform_int_distribution<int> multiplicity(1, 2);
  std::vector<double> knots(static_cast<std::size_t>(p) + 1, 0.0);
  knots.insert(knots.end(), static_cast<std::size_t>(multiplicity(rng)), 1.0 / 3.0);
  knots.insert(knots.end(), static_cast<std::size_t>(multiplicity(rng)), 2.0 / 3.0);
  knots.insert(knots.end(), static_cast<std::size_t>(p) + 1, 1.0);
  return knots;
}

enum class Knots { kRandomClamped, kRandomUnclamped, kThirds };

// The twelve curves of a bi-quintic surface, each in its own random B-spline space of degree
// 5..7: up to three random interior knots (some repeated), clamped or not, or the knots 1/3 and
// 2/3 of varying multiplicity (the same knot values in every curve, as seed 000's curves have).
CoonsBoundaryData biquintic_data(const BiquinticSurface& s, std::mt19937& rng, Knots kind,
                                 int& highest_u, int& highest_v) {
  std::uniform_int_distribution<int> degree(5, 7);
  std::uniform_int_distribution<int> interior(0, 3);
  auto curve = [&](bool in_u, int order, double at, int& highest) {
    const int p = degree(rng);
    highest = std::max(highest, p);
    const auto knots =
        kind == Knots::kThirds
            ? knots_at_thirds(p, rng)
            : random_knot_vector(p, 0.0, 1.0, interior(rng), 2, kind == Knots::kRandomClamped, rng);
    return polynomial_curve(s.side_polynomial(in_u, order, at), p, knots);
  };
  auto side = [&](bool in_u, double at, int& highest) {
    return CoonsSide{curve(in_u, 0, at, highest), curve(in_u, 1, at, highest),
                     curve(in_u, 2, at, highest)};
  };
  highest_u = highest_v = 5;
  CoonsBoundaryData data;
  data.v0 = side(true, 0.0, highest_u);
  data.v1 = side(true, 1.0, highest_u);
  data.u0 = side(false, 0.0, highest_v);
  data.u1 = side(false, 1.0, highest_v);
  return data;
}

double net_size(const BSplineSurface& patch) {
  double size = 0.0;
  for (const auto& p : patch.control_points()) size = std::max(size, p.norm());
  return size;
}

// Largest |patch partial (k, l) - exact.partial(k, l, u, v)| on an (n + 1) x (n + 1) grid.
template <class Exact>
std::array<std::array<double, 3>, 3> grid_partial_errors(const BSplineSurface& patch,
                                                         const Exact& exact, int n) {
  std::array<std::array<double, 3>, 3> worst{};
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
      const SurfacePartials d = patch.derivatives(u, v, 2, 2);
      for (int k = 0; k <= 2; ++k) {
        for (int l = 0; l <= 2; ++l) {
          worst[k][l] = std::max(worst[k][l], (d(k, l) - exact.partial(k, l, u, v)).norm());
        }
      }
    }
  }
  return worst;
}

// The Boolean sum reproduces every surface in the range of both blends, so bi-quintic data,
// whatever B-spline spaces carry them, give back the bi-quintic surface with all partials.
void check_reproduces_biquintic(Knots kind) {
  std::mt19937 rng(2024 + static_cast<int>(kind));
  double worst_net = 0.0, worst_partial = 0.0;
  for (int trial = 0; trial < 6; ++trial) {
    const BiquinticSurface s = random_biquintic(rng);
    int highest_u = 0, highest_v = 0;
    const CoonsBoundaryData data = biquintic_data(s, rng, kind, highest_u, highest_v);
    for (const auto& m : coons_corner_mismatches(data)) {
      EXPECT_LT(m.distance(), 1e-12 * s.scale(m.order_u, m.order_v));
    }
    const BSplineSurface patch = coons_patch(data);
    EXPECT_EQ(patch.degree_u(), highest_u);
    EXPECT_EQ(patch.degree_v(), highest_v);
    // The exact control net of S in the patch's spline space, by blossoming.
    const auto mu = testing::blossom_matrix(patch.knots_u(), patch.degree_u());
    const auto mv = testing::blossom_matrix(patch.knots_v(), patch.degree_v());
    const double size = net_size(patch);
    for (int i = 0; i < patch.count_u(); ++i) {
      for (int j = 0; j < patch.count_v(); ++j) {
        Eigen::Vector3d exact = Eigen::Vector3d::Zero();
        for (int a = 0; a <= 5; ++a) {
          for (int b = 0; b <= 5; ++b) exact += s.a[a][b] * mu[i][a] * mv[j][b];
        }
        const double error = (patch.control_point(i, j) - exact).norm() / size;
        worst_net = std::max(worst_net, error);
        EXPECT_LT(error, 1e-12) << "trial " << trial << " control point (" << i << ", " << j << ")";
      }
    }
    // Partials are compared relative to the rounding the evaluation itself has there
    // (partial_rounding_scale: max |P| p!/(p-k)! / h^k ...); the net check above is the exact one.
    const auto errors = grid_partial_errors(patch, s, 20);
    for (int k = 0; k <= 2; ++k) {
      for (int l = 0; l <= 2; ++l) {
        const double error = errors[k][l] / partial_rounding_scale(patch, k, l);
        worst_partial = std::max(worst_partial, error);
        EXPECT_LT(error, 1e-12) << "trial " << trial << " partial (" << k << ", " << l << ")";
      }
    }
  }
  static constexpr const char* kNames[] = {"random clamped", "random unclamped", "1/3, 2/3"};
  std::cout << "[ measure ] Coons patch of bi-quintic data (" << kNames[static_cast<int>(kind)]
            << " knots): control net max relative error " << worst_net
            << ", partials up to (2, 2) on a 21 x 21 grid max error / partial_rounding_scale "
            << worst_partial << "\n";
}

TEST(CoonsPatch, ReproducesBiquinticSurfaceFromClampedCurves) {
  check_reproduces_biquintic(Knots::kRandomClamped);
}

TEST(CoonsPatch, ReproducesBiquinticSurfaceFromUnclampedCurves) {
  check_reproduces_biquintic(Knots::kRandomUnclamped);
}

TEST(CoonsPatch, ReproducesBiquinticSurfaceFromCurvesWithTheSameKnotValues) {
  check_reproduces_biquintic(Knots::kThirds);
}

// ---- Compatible, non-polynomial data ---------------------------------------------------

using Jets = std::array<CornerJet, kCoonsCornerCount>;

Jets random_jets(std::mt19937& rng) {
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  Jets jets;
  for (auto& jet : jets) {
    for (auto& row : jet) {
      for (auto& p : row) p = {coordinate(rng), coordinate(rng), coordinate(rng)};
    }
  }
  // Keep the corner positions apart so the patch looks like a patch.
  jets[1][0][0] += Eigen::Vector3d(3.0, 0.0, 0.0);
  jets[2][0][0] += Eigen::Vector3d(0.0, 3.0, 0.0);
  jets[3][0][0] += Eigen::Vector3d(3.0, 3.0, 0.0);
  return jets;
}

// A degree-n Bezier curve (n >= 5) with the given value, first and second derivative at both
// ends and random inner control points: b1 = b0 + f'/n, b2 = 2 b1 - b0 + f''/(n (n-1)).
Curve3 bezier_with_end_jets(const std::array<Eigen::Vector3d, 3>& at0,
                            const std::array<Eigen::Vector3d, 3>& at1, int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  std::vector<Eigen::Vector3d> b(static_cast<std::size_t>(n) + 1);
  const double nn = n * (n - 1.0);
  b[0] = at0[0];
  b[1] = b[0] + at0[1] / n;
  b[2] = 2.0 * b[1] - b[0] + at0[2] / nn;
  b[n] = at1[0];
  b[n - 1] = b[n] - at1[1] / n;
  b[n - 2] = 2.0 * b[n - 1] - b[n] + at1[2] / nn;
  for (int i = 3; i <= n - 3; ++i) {
    b[i] = 0.5 * (b[2] + b[n - 2]) + Eigen::Vector3d(coordinate(rng), coordinate(rng), 0.0);
  }
  std::vector<double> knots(static_cast<std::size_t>(n) + 1, 0.0);
  knots.insert(knots.end(), static_cast<std::size_t>(n) + 1, 1.0);
  return Curve3(n, knots, b);
}

// Curves matching one jet set: on the sides v = 0, 1 Appendix E's cubic B-splines (knots 1/3,
// 2/3) when v_side_degree is 3, else Bezier curves of that degree with random inner control
// points; on the sides u = 0, 1 such Bezier curves of u_side_degree (>= 5).
CoonsBoundaryData compatible_data(const Jets& jets, std::mt19937& rng, int v_side_degree = 3,
                                  int u_side_degree = 7) {
  CoonsBoundaryData data;
  for (int j = 0; j < 2; ++j) {
    const CornerJet& left = jets[0 + 2 * j];
    const CornerJet& right = jets[1 + 2 * j];
    std::array<Curve3, 3> curves;
    for (int l = 0; l < 3; ++l) {
      curves[l] =
          v_side_degree == 3
              ? bspline_from_end_jets<3>(left[0][l], left[1][l], left[2][l], right[0][l],
                                         -right[1][l], right[2][l])
              : bezier_with_end_jets({left[0][l], left[1][l], left[2][l]},
                                     {right[0][l], right[1][l], right[2][l]}, v_side_degree, rng);
    }
    (j == 0 ? data.v0 : data.v1) = CoonsSide{curves[0], curves[1], curves[2]};
  }
  for (int i = 0; i < 2; ++i) {
    const CornerJet& bottom = jets[i + 0];
    const CornerJet& top = jets[i + 2];
    std::array<Curve3, 3> curves;
    for (int k = 0; k < 3; ++k) {
      curves[k] = bezier_with_end_jets(bottom[k], top[k], u_side_degree, rng);
    }
    (i == 0 ? data.u0 : data.u1) = CoonsSide{curves[0], curves[1], curves[2]};
  }
  return data;
}

// Largest error of the patch's partial d^order / d(across)^order against the input curve along
// one side, at `samples` + 1 points: absolute, and relative to partial_rounding_scale.
struct SideError {
  double absolute = 0.0;
  double relative = 0.0;
};

SideError side_error(const BSplineSurface& patch, const Curve3& curve, bool in_u, double at,
                     int order, int samples) {
  const double scale =
      in_u ? partial_rounding_scale(patch, 0, order) : partial_rounding_scale(patch, order, 0);
  SideError worst;
  for (int s = 0; s <= samples; ++s) {
    const double t = static_cast<double>(s) / samples;
    const double u = in_u ? t : at, v = in_u ? at : t;
    const SurfacePartials d = patch.derivatives(u, v, 2, 2);
    const Eigen::Vector3d value = in_u ? d(0, order) : d(order, 0);
    worst.absolute = std::max(worst.absolute, (value - curve.evaluate(t)).norm());
  }
  worst.relative = worst.absolute / scale;
  return worst;
}

std::array<const Curve3*, 3> curves_of(const CoonsSide& side) {
  return {&side.boundary, &side.cross_derivative, &side.second_cross_derivative};
}

// Degrees (3, 7): the paper's cubic edge curves in u; (9, 9): like seed 000's G; (11, 11): the
// single-span option of notes/g2-coons.md. Patch degrees (5, 7), (9, 9), (11, 11).
TEST(CoonsPatch, ReproducesCompatibleNonPolynomialBoundaryData) {
  std::mt19937 rng(99);
  for (const auto& [v_side_degree, u_side_degree] : {std::pair{3, 7}, {9, 9}, {11, 11}}) {
    double worst_mismatch = 0.0, worst_side = 0.0, worst_absolute = 0.0;
    for (int trial = 0; trial < 5; ++trial) {
      const CoonsBoundaryData data =
          compatible_data(random_jets(rng), rng, v_side_degree, u_side_degree);
      for (const auto& m : coons_corner_mismatches(data)) {
        worst_mismatch = std::max(worst_mismatch, m.distance());
        EXPECT_LT(m.distance(), 1e-12);
      }
      const BSplineSurface patch = coons_patch(data);
      EXPECT_EQ(patch.degree_u(), std::max(5, v_side_degree));
      EXPECT_EQ(patch.degree_v(), u_side_degree);
      const std::array<std::pair<const CoonsSide*, bool>, 4> sides = {
          {{&data.v0, true}, {&data.v1, true}, {&data.u0, false}, {&data.u1, false}}};
      for (int s = 0; s < 4; ++s) {
        const auto curves = curves_of(*sides[s].first);
        for (int order = 0; order <= 2; ++order) {
          const SideError error =
              side_error(patch, *curves[order], sides[s].second, s % 2, order, 64);
          worst_side = std::max(worst_side, error.relative);
          worst_absolute = std::max(worst_absolute, error.absolute);
          EXPECT_LT(error.relative, 1e-12)
              << "degrees " << v_side_degree << ", " << u_side_degree << " trial " << trial
              << " side " << s << " order " << order;
        }
      }
    }
    std::cout << "[ measure ] compatible data, curve degrees (" << v_side_degree << ", "
              << u_side_degree << "): max corner mismatch " << worst_mismatch
              << ", side error (65 points, orders 0..2) max " << worst_absolute
              << ", max / partial_rounding_scale " << worst_side << "\n";
  }
}

// The patch's cross derivatives on the sides against finite differences of its own values
// (independent of the kernel's derivative evaluation).
TEST(CoonsPatch, CrossDerivativesMatchFiniteDifferences) {
  std::mt19937 rng(5);
  const CoonsBoundaryData data = compatible_data(random_jets(rng), rng);
  const BSplineSurface patch = coons_patch(data);
  // One-sided fourth-order differences with h = 1e-3: truncation ~ h^4 |d^5 S/dv^5| / 5 and
  // ~ h^4 |d^6 S/dv^6| for these degree-7 polynomials in v (< 1e-6), rounding < 1e-7.
  const double h = 1e-3;
  double worst = 0.0;
  for (int s = 0; s <= 32; ++s) {
    const double u = s / 32.0;
    for (int j = 0; j < 2; ++j) {
      const CoonsSide& side = j == 0 ? data.v0 : data.v1;
      const double sign = j == 0 ? 1.0 : -1.0;
      std::array<Eigen::Vector3d, 6> f;
      for (int i = 0; i < 6; ++i) f[i] = patch.evaluate(u, j + sign * i * h);
      const Eigen::Vector3d first =
          sign * (-25.0 * f[0] + 48.0 * f[1] - 36.0 * f[2] + 16.0 * f[3] - 3.0 * f[4]) / (12 * h);
      const Eigen::Vector3d second =
          (45.0 * f[0] - 154.0 * f[1] + 214.0 * f[2] - 156.0 * f[3] + 61.0 * f[4] - 10.0 * f[5]) /
          (12 * h * h);
      const double e1 = (first - side.cross_derivative.evaluate(u)).norm();
      const double e2 = (second - side.second_cross_derivative.evaluate(u)).norm();
      worst = std::max({worst, e1, e2});
      EXPECT_LT(e1, 1e-5) << "u " << u << " side v = " << j;
      EXPECT_LT(e2, 1e-5) << "u " << u << " side v = " << j;
    }
  }
  std::cout << "[ measure ] cross derivatives on v = 0, 1 vs finite differences: max error "
            << worst << "\n";
}

// ---- A non-polynomial surface -----------------------------------------------------------

// A quarter of the torus with radii 2 and 1: S(u, v) = T(A u, B v), A = B = pi / 2, with
// T(phi, theta) = ((2 + cos theta) cos phi, (2 + cos theta) sin phi, sin theta).
struct TorusPiece {
  static constexpr double kA = std::numbers::pi / 2.0;
  static constexpr double kB = std::numbers::pi / 2.0;

  Eigen::Vector3d partial(int k, int l, double u, double v) const {
    const double phi = kA * u + k * std::numbers::pi / 2.0;
    const double theta = kB * v + l * std::numbers::pi / 2.0;
    const double ring = (l == 0 ? 2.0 : 0.0) + std::pow(kB, l) * std::cos(theta);
    const double a = std::pow(kA, k);
    return {a * std::cos(phi) * ring, a * std::sin(phi) * ring,
            k == 0 ? std::pow(kB, l) * std::sin(theta) : 0.0};
  }
};

// The curve t -> d^order S / d(across)^order on one side, interpolated at the Greville sites of
// degree 7 with 10 uniform interior knots (a scheme that reproduces polynomials of degree 7).
Curve3 torus_side_curve(const TorusPiece& s, bool in_u, double at, int order) {
  const int degree = 7;
  std::vector<double> knots(degree + 1, 0.0);
  for (int i = 1; i <= 10; ++i) knots.push_back(i / 11.0);
  knots.insert(knots.end(), degree + 1, 1.0);
  return to_curve<3>(interpolate_at_greville(degree, knots, 3, [&](double t, KnotSide) {
    const Eigen::Vector3d p = in_u ? s.partial(0, order, t, at) : s.partial(order, 0, at, t);
    return Eigen::RowVectorXd(p.transpose());
  }));
}

// The patch from interpolated torus data approximates the torus. Error sources: the curve
// interpolation (degree 7, h = 1/11) and the Boolean sum's remainder (I - P1)(I - P2) S, at
// most (max |t^3 (1-t)^3| / 6!)^2 max |d^12 S / du^6 dv^6| = (1/46080)^2 A^6 B^6 3 < 4e-7 in
// position. Each derivative of the remainder costs about a factor 4 (for t^3 (1-t)^3) times A;
// the tolerances are these bounds rounded up.
TEST(CoonsPatch, ApproximatesTorusPieceFromInterpolatedCurves) {
  const TorusPiece torus;
  CoonsBoundaryData data;
  for (int j = 0; j < 2; ++j) {
    (j == 0 ? data.v0 : data.v1) =
        CoonsSide{torus_side_curve(torus, true, j, 0), torus_side_curve(torus, true, j, 1),
                  torus_side_curve(torus, true, j, 2)};
    (j == 0 ? data.u0 : data.u1) =
        CoonsSide{torus_side_curve(torus, false, j, 0), torus_side_curve(torus, false, j, 1),
                  torus_side_curve(torus, false, j, 2)};
  }
  double curve_error = 0.0;
  for (int side = 0; side < 4; ++side) {
    const bool in_u = side < 2;
    const double at = side % 2;
    const CoonsSide& c = side == 0 ? data.v0 : side == 1 ? data.v1 : side == 2 ? data.u0 : data.u1;
    for (int order = 0; order <= 2; ++order) {
      for (int s = 0; s <= 200; ++s) {
        const double t = s / 200.0;
        const Eigen::Vector3d exact =
            in_u ? torus.partial(0, order, t, at) : torus.partial(order, 0, at, t);
        curve_error = std::max(curve_error, (curves_of(c)[order]->evaluate(t) - exact).norm());
      }
    }
  }
  double mismatch = 0.0;
  for (const auto& m : coons_corner_mismatches(data)) mismatch = std::max(mismatch, m.distance());

  const BSplineSurface patch = coons_patch(data);
  const auto worst = grid_partial_errors(patch, torus, 40);
  EXPECT_LT(worst[0][0], 1e-6);
  EXPECT_LT(std::max(worst[1][0], worst[0][1]), 1e-5);
  EXPECT_LT(std::max({worst[2][0], worst[1][1], worst[0][2]}), 1e-4);
  std::cout << "[ measure ] torus quarter: curve interpolation error " << curve_error
            << ", corner mismatch " << mismatch << ", patch error: position " << worst[0][0]
            << ", first partials " << std::max(worst[1][0], worst[0][1]) << ", second partials "
            << std::max({worst[2][0], worst[1][1], worst[0][2]}) << ", S_uuvv " << worst[2][2]
            << "\n";
}

// ---- Smoothness inside the patch ---------------------------------------------------------

// Largest jump of the patch's partials (k, l), k + l <= 2, across the knot line u = knot,
// sampled at 33 values of v; jumps[k][l].
std::array<std::array<double, 3>, 3> jumps_across_u(
    const BSplineSurface& patch, double knot,
    const std::function<Eigen::Vector3d(int, int, double)>& expected_jump) {
  std::array<std::array<double, 3>, 3> worst{};
  for (int s = 0; s <= 32; ++s) {
    const double v = s / 32.0;
    const SurfacePartials left = patch.derivatives(knot, v, 2, 2, KnotSide::kLeft);
    const SurfacePartials right = patch.derivatives(knot, v, 2, 2, KnotSide::kRight);
    for (int k = 0; k <= 2; ++k) {
      for (int l = 0; k + l <= 2; ++l) {
        const Eigen::Vector3d jump = right(k, l) - left(k, l);
        worst[k][l] = std::max(worst[k][l], (jump - expected_jump(k, l, v)).norm());
      }
    }
  }
  return worst;
}

// The patch is exactly as smooth across an interior knot line as the curves that carry the
// knot: C2 Appendix E curves give no jump in any partial up to order 2 at u = 1/3; giving
// S_vv(u, 0) a kink there (knot of multiplicity 3, inner control point moved) puts the jump
// [S_vv(., 0)'](1/3) H2(v) into S_u(1/3, v): the crease of notes/g2-coons.md, measured.
TEST(CoonsPatch, InteriorKnotLinesAreAsSmoothAsTheCurves) {
  std::mt19937 rng(41);
  CoonsBoundaryData data = compatible_data(random_jets(rng), rng);
  const auto no_jump = [](int, int, double) { return Eigen::Vector3d::Zero().eval(); };
  const auto smooth = jumps_across_u(coons_patch(data), 1.0 / 3.0, no_jump);
  double smooth_worst = 0.0;
  for (int k = 0; k <= 2; ++k) {
    for (int l = 0; k + l <= 2; ++l) {
      EXPECT_LT(smooth[k][l], 1e-11) << k << ", " << l;
      smooth_worst = std::max(smooth_worst, smooth[k][l]);
    }
  }

  const Curve3 c2 =
      refine_knots(data.v0.second_cross_derivative, std::vector<double>{1.0 / 3.0, 1.0 / 3.0});
  std::vector<Eigen::Vector3d> points = c2.control_points();
  ASSERT_EQ(points.size(), 8u);
  points[3] += Eigen::Vector3d(0.5, -0.25, 1.0);  // the point the curve passes at u = 1/3
  data.v0.second_cross_derivative = Curve3(c2.degree(), c2.knots(), points);
  for (const auto& m : coons_corner_mismatches(data)) EXPECT_LT(m.distance(), 1e-12);
  const auto& g = data.v0.second_cross_derivative;
  const Eigen::Vector3d kink = g.derivatives(1.0 / 3.0, 1, KnotSide::kRight)[1] -
                               g.derivatives(1.0 / 3.0, 1, KnotSide::kLeft)[1];
  ASSERT_GT(kink.norm(), 1.0);
  const auto creased = jumps_across_u(coons_patch(data), 1.0 / 3.0, [&](int k, int l, double v) {
    Eigen::Vector3d jump = Eigen::Vector3d::Zero();
    if (k == 1) jump = kink * quintic_hermite(2, l, v);
    return jump;
  });
  for (int k = 0; k <= 1; ++k) {
    for (int l = 0; k + l <= 1; ++l) EXPECT_LT(creased[k][l], 1e-11) << k << ", " << l;
  }
  std::cout << "[ measure ] C2 curves: max jump across u = 1/3 (orders <= 2) " << smooth_worst
            << "; kinked S_vv(u, 0) (|[G']| = " << kink.norm() << "): S_u jump - [G'] H2(v) max "
            << creased[1][0] << "\n";
}

// ---- Incompatible data ------------------------------------------------------------------

// Only the mismatch at (corner, partial) is non-zero, of size `size`.
void expect_single_mismatch(const CoonsBoundaryData& data, int corner_u, int corner_v, int order_u,
                            int order_v, double size) {
  for (const auto& m : coons_corner_mismatches(data)) {
    const bool perturbed = m.corner_u == corner_u && m.corner_v == corner_v &&
                           m.order_u == order_u && m.order_v == order_v;
    const std::string where = "corner (" + std::to_string(m.corner_u) + ", " +
                              std::to_string(m.corner_v) + ") partial (" +
                              std::to_string(m.order_u) + ", " + std::to_string(m.order_v) + ")";
    if (perturbed) {
      EXPECT_NEAR(m.distance(), size, 1e-12 * size) << where;
    } else {
      EXPECT_LT(m.distance(), 1e-12) << where;
    }
  }
}

// A twist S_uv(0, 0) that the side v = 0 (through S_v(u, 0)'(0)) and the side u = 0 (through
// S_u(0, v)'(0)) disagree on: reported at corner (0, 0), partial (1, 1) only. The patch keeps
// the sides u = 0, 1 and S(u, 0), S_vv(u, 0); S_v(u, 0) is off by exactly -delta H1(u).
TEST(CoonsPatch, IncompatibleTwistIsReportedAndBlendedIntoOneSide) {
  std::mt19937 rng(17);
  const Jets jets = random_jets(rng);
  CoonsBoundaryData data = compatible_data(jets, rng);
  const Eigen::Vector3d delta(0.25, -0.5, 0.125);
  const CornerJet& left = jets[0];
  const CornerJet& right = jets[1];
  data.v0.cross_derivative = bspline_from_end_jets<3>(left[0][1], left[1][1] + delta, left[2][1],
                                                      right[0][1], -right[1][1], right[2][1]);
  expect_single_mismatch(data, 0, 0, 1, 1, delta.norm());

  const BSplineSurface patch = coons_patch(data);
  for (int order = 0; order <= 2; ++order) {
    EXPECT_LT(side_error(patch, *curves_of(data.u0)[order], false, 0.0, order, 64).relative, 1e-12);
    EXPECT_LT(side_error(patch, *curves_of(data.u1)[order], false, 1.0, order, 64).relative, 1e-12);
    EXPECT_LT(side_error(patch, *curves_of(data.v1)[order], true, 1.0, order, 64).relative, 1e-12);
  }
  EXPECT_LT(side_error(patch, data.v0.boundary, true, 0.0, 0, 64).relative, 1e-12);
  EXPECT_LT(side_error(patch, data.v0.second_cross_derivative, true, 0.0, 2, 64).relative, 1e-12);
  double worst = 0.0;
  for (int s = 0; s <= 64; ++s) {
    const double u = s / 64.0;
    const Eigen::Vector3d expected =
        data.v0.cross_derivative.evaluate(u) - delta * quintic_hermite(1, 0, u);
    worst = std::max(worst, (patch.derivatives(u, 0.0, 0, 1)(0, 1) - expected).norm());
  }
  EXPECT_LT(worst, 1e-12);
  std::cout << "[ measure ] twist mismatch |delta| = " << delta.norm()
            << ": S_v(u, 0) - (input - delta H1(u)) max error " << worst << "\n";
}

// A second-order tangent S_uu(1, 1) on which the side u = 1 (S_uu(1, v) at v = 1) disagrees:
// corner (1, 1), partial (2, 0); the patch's S(u, 1) is off by H5(u) (from_u - from_v).
TEST(CoonsPatch, IncompatibleSecondTangentIsReportedAtItsCorner) {
  std::mt19937 rng(23);
  const Jets jets = random_jets(rng);
  CoonsBoundaryData data = compatible_data(jets, rng);
  const Eigen::Vector3d delta(-1.0, 0.5, 2.0);
  std::vector<Eigen::Vector3d> points = data.u1.second_cross_derivative.control_points();
  // Shifting the last three control points moves the value at v = 1 but not the derivatives.
  for (std::size_t i = points.size() - 3; i < points.size(); ++i) points[i] += delta;
  data.u1.second_cross_derivative = Curve3(data.u1.second_cross_derivative.degree(),
                                           data.u1.second_cross_derivative.knots(), points);
  expect_single_mismatch(data, 1, 1, 2, 0, delta.norm());

  const BSplineSurface patch = coons_patch(data);
  EXPECT_LT(side_error(patch, data.u1.second_cross_derivative, false, 1.0, 2, 64).relative, 1e-12);
  double worst = 0.0;
  for (int s = 0; s <= 64; ++s) {
    const double u = s / 64.0;
    const Eigen::Vector3d expected =
        data.v1.boundary.evaluate(u) + delta * quintic_hermite(5, 0, u);
    worst = std::max(worst, (patch.evaluate(u, 1.0) - expected).norm());
  }
  EXPECT_LT(worst, 1e-12);
}

// ---- Counter-clockwise side data ----------------------------------------------------------

// A quintic polynomial curve t -> f(t), by interpolation at the Greville sites of one Bezier
// span (exact for polynomials of degree <= 5).
Curve3 quintic_curve(const std::function<Eigen::Vector3d(double)>& f) {
  return to_curve<3>(interpolate_at_greville(
      5, {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0}, 3,
      [&](double t, KnotSide) { return Eigen::RowVectorXd(f(t).transpose()); }));
}

// Edge data of a bi-quintic surface given counter-clockwise with inward cross derivatives:
// south I(t) = S(t, 0), R = S_v; east S(1, t), R = -S_u; north S(1 - t, 1), R = -S_v;
// west S(0, 1 - t), R = S_u; G is the second derivative in the same inward direction.
TEST(CoonsPatch, CounterClockwiseSideDataGiveTheSameSurface) {
  std::mt19937 rng(8);
  const BiquinticSurface s = random_biquintic(rng);
  const std::array<std::function<Eigen::Vector2d(double)>, 4> at = {
      [](double t) { return Eigen::Vector2d(t, 0.0); },
      [](double t) { return Eigen::Vector2d(1.0, t); },
      [](double t) { return Eigen::Vector2d(1.0 - t, 1.0); },
      [](double t) { return Eigen::Vector2d(0.0, 1.0 - t); }};
  const std::array<Eigen::Vector2i, 4> inward = {Eigen::Vector2i(0, 1), Eigen::Vector2i(-1, 0),
                                                 Eigen::Vector2i(0, -1), Eigen::Vector2i(1, 0)};
  std::array<CoonsCcwSide, 4> sides;
  for (int k = 0; k < 4; ++k) {
    auto derivative = [&, k](int order) {
      return quintic_curve([&, k, order](double t) {
        const Eigen::Vector2d uv = at[k](t);
        const int du = inward[k](0) != 0 ? order : 0;
        const int dv = inward[k](1) != 0 ? order : 0;
        const double sign = std::pow(inward[k](0) + inward[k](1), order);
        return (sign * s.partial(du, dv, uv(0), uv(1))).eval();
      });
    };
    sides[k] = {derivative(0), derivative(1), derivative(2)};
  }
  const BSplineSurface patch = coons_patch(coons_data_from_ccw_sides(sides));
  const auto errors = grid_partial_errors(patch, s, 20);
  for (int k = 0; k <= 2; ++k) {
    for (int l = 0; l <= 2; ++l) {
      EXPECT_LT(errors[k][l] / partial_rounding_scale(patch, k, l), 1e-12) << k << ", " << l;
    }
  }
  EXPECT_LT(errors[0][0] / s.scale(0, 0), 1e-13);

  sides[2].inward_derivative = Curve3();
  expect_input_error([&] { coons_data_from_ccw_sides(sides); },
                     "north side's inward derivative curve is empty");
}

// ---- Bad input --------------------------------------------------------------------------

TEST(CoonsPatch, RejectsEmptyAndMisparametrisedCurves) {
  std::mt19937 rng(3);
  const CoonsBoundaryData good = compatible_data(random_jets(rng), rng);

  CoonsBoundaryData empty = good;
  empty.u1.cross_derivative = Curve3();
  expect_input_error([&] { coons_patch(empty); }, "S_u(1, v) is empty");

  CoonsBoundaryData stretched = good;
  const Curve3& c = good.v1.second_cross_derivative;
  std::vector<double> knots = c.knots();
  for (double& t : knots) t *= 2.0;
  stretched.v1.second_cross_derivative = Curve3(c.degree(), knots, c.control_points());
  expect_input_error([&] { coons_corner_mismatches(stretched); }, "S_vv(u, 1) has the domain");
  EXPECT_THROW(coons_patch(stretched), InputError);
}

}  // namespace
}  // namespace meshspline::spline
