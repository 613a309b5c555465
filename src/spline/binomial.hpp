#pragma once
// Binomial coefficients C(n, k) for 0 <= k <= n <= kMaxBinomial (twice the largest degree, for
// products of two pieces), from Pascal's triangle: exact in double.
#include <array>
#include <cstddef>

#include "spline/basis.hpp"

namespace meshspline::spline {

inline constexpr int kMaxBinomial = 2 * kMaxDegree;

inline constexpr auto kBinomialTable = [] {
  std::array<std::array<double, kMaxBinomial + 1>, kMaxBinomial + 1> c{};
  for (int n = 0; n <= kMaxBinomial; ++n) {
    c[n][0] = c[n][n] = 1.0;
    for (int k = 1; k < n; ++k) c[n][k] = c[n - 1][k - 1] + c[n - 1][k];
  }
  return c;
}();

constexpr double binomial(int n, int k) {
  return kBinomialTable[static_cast<std::size_t>(n)][static_cast<std::size_t>(k)];
}

}  // namespace meshspline::spline
