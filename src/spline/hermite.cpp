#include "spline/hermite.hpp"

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "meshspline/error.hpp"

namespace meshspline::spline {
namespace {

using Coefficients = std::array<double, kQuinticHermiteCount>;

// Monomial coefficients: H_k(t) = sum_i kMonomial[k][i] t^i (derived in
// scripts/derivations/appendix_e_and_quintic_hermite.py).
constexpr std::array<Coefficients, kQuinticHermiteCount> kMonomial = {{
    {1.0, 0.0, 0.0, -10.0, 15.0, -6.0},
    {0.0, 1.0, 0.0, -6.0, 8.0, -3.0},
    {0.0, 0.0, 0.5, -1.5, 1.5, -0.5},
    {0.0, 0.0, 0.0, 10.0, -15.0, 6.0},
    {0.0, 0.0, 0.0, -4.0, 7.0, -3.0},
    {0.0, 0.0, 0.0, 0.5, -1.0, 0.5},
}};

void check_index(int index) {
  if (index < 0 || index >= kQuinticHermiteCount) {
    throw InputError("quintic Hermite basis: index " + std::to_string(index) + " is outside 0..5");
  }
}

}  // namespace

double quintic_hermite(int index, int order, double t) {
  check_index(index);
  if (order < 0) {
    throw InputError("quintic Hermite basis: derivative order " + std::to_string(order) +
                     " is negative");
  }
  const Coefficients& a = kMonomial[static_cast<std::size_t>(index)];
  double value = 0.0;
  for (int i = kQuinticHermiteCount - 1; i >= order; --i) {
    double falling_factorial = 1.0;  // i (i-1) ... (i-order+1)
    for (int j = 0; j < order; ++j) falling_factorial *= i - j;
    value = value * t + falling_factorial * a[static_cast<std::size_t>(i)];
  }
  return value;
}

ScalarCurve quintic_hermite_bezier(int index) {
  check_index(index);
  std::vector<ScalarCurve::Point> jet0(3, ScalarCurve::Point::Zero());
  std::vector<ScalarCurve::Point> jet1(3, ScalarCurve::Point::Zero());
  (index < 3 ? jet0 : jet1)[static_cast<std::size_t>(index % 3)](0) = 1.0;
  return hermite_bezier<1>(jet0, jet1);
}

}  // namespace meshspline::spline
