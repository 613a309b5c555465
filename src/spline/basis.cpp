#include "spline/basis.hpp"

#include <algorithm>
#include <cassert>
#include <utility>

namespace meshspline::spline {

int find_span(std::span<const double> knots, int degree, double t, KnotSide side) {
  const int count = static_cast<int>(knots.size()) - degree - 1;
  // Candidate right ends knots[degree+1 .. count]; the span is the one before the first
  // right end past t (kRight) or at/past t (kLeft), clamped to the last span.
  const auto first = knots.begin() + degree + 1;
  const auto last = knots.begin() + count + 1;
  const auto right_end = side == KnotSide::kRight ? std::upper_bound(first, last, t)
                                                  : std::lower_bound(first, last, t);
  if (right_end == last) return count - 1;
  return static_cast<int>(right_end - knots.begin()) - 1;
}

// A2.2.
BasisValues basis_functions(std::span<const double> knots, int degree, int span, double t) {
  assert(degree >= 0 && degree <= kMaxDegree);
  BasisValues values;
  std::array<double, kMaxDegree + 1> left;
  std::array<double, kMaxDegree + 1> right;
  values[0] = 1.0;
  for (int j = 1; j <= degree; ++j) {
    left[j] = t - knots[span + 1 - j];
    right[j] = knots[span + j] - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double temp = values[r] / (right[r + 1] + left[j - r]);
      values[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    values[j] = saved;
  }
  return values;
}

// A2.3.
BasisDerivatives basis_function_derivatives(std::span<const double> knots, int degree, int span,
                                            double t, int order) {
  assert(degree >= 0 && degree <= kMaxDegree && order >= 0);
  const int p = degree;
  const int n = std::min(order, p);
  // ndu[j][r], r < j: knot differences; ndu[r][j], r <= j: basis functions of degree j.
  std::array<std::array<double, kMaxDegree + 1>, kMaxDegree + 1> ndu;
  std::array<double, kMaxDegree + 1> left;
  std::array<double, kMaxDegree + 1> right;
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = t - knots[span + 1 - j];
    right[j] = knots[span + j] - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }

  BasisDerivatives ders;
  for (int j = 0; j <= p; ++j) ders[0][j] = ndu[j][p];

  std::array<std::array<double, kMaxDegree + 1>, 2> a;
  for (int r = 0; r <= p; ++r) {
    int s1 = 0;
    int s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= n; ++k) {
      double d = 0.0;
      const int rk = r - k;
      const int pk = p - k;
      if (r >= k) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = r - 1 <= pk ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
        d += a[s2][k] * ndu[r][pk];
      }
      ders[k][r] = d;
      std::swap(s1, s2);
    }
  }
  double factor = p;
  for (int k = 1; k <= n; ++k) {
    for (int j = 0; j <= p; ++j) ders[k][j] *= factor;
    factor *= p - k;
  }
  return ders;
}

}  // namespace meshspline::spline
