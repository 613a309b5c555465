#pragma once
// Two-point Hermite interpolation in one Bezier span, and the quintic Hermite basis on [0, 1],
// the blending functions of the second-order Coons patch (seed 000 Sec. 6.7, Coons [31]).
#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "meshspline/bspline_curve.hpp"
#include "meshspline/error.hpp"
#include "spline/basis.hpp"

namespace meshspline::spline {

// The Bezier curve on [0, 1] of degree n = jet0.size() + jet1.size() - 1 with
// d^j c / dt^j (0) = jet0[j] and d^j c / dt^j (1) = jet1[j] (plain derivatives, no sign change).
// From f^(j)(0) = n!/(n-j)! Delta^j b_0:  b_i = sum_{j <= i} C(i, j) (n-j)!/n! f^(j)(0), and
// b_(n-i) likewise from (-1)^j f^(j)(1). Throws InputError if a jet is empty or n > kMaxDegree.
template <int Dim>
BSplineCurve<Dim> hermite_bezier(const std::vector<Eigen::Matrix<double, Dim, 1>>& jet0,
                                 const std::vector<Eigen::Matrix<double, Dim, 1>>& jet1) {
  const int n = static_cast<int>(jet0.size() + jet1.size()) - 1;
  if (jet0.empty() || jet1.empty() || n > kMaxDegree) {
    throw InputError("Hermite Bezier: end jets of " + std::to_string(jet0.size()) + " and " +
                     std::to_string(jet1.size()) + " derivatives; each needs 1 or more and" +
                     " the degree (their sum - 1) at most " + std::to_string(kMaxDegree));
  }
  std::vector<Eigen::Matrix<double, Dim, 1>> b(static_cast<std::size_t>(n) + 1);
  auto from_end = [n](const std::vector<Eigen::Matrix<double, Dim, 1>>& jet, int i, double sign) {
    Eigen::Matrix<double, Dim, 1> point = Eigen::Matrix<double, Dim, 1>::Zero();
    double binomial = 1.0;  // C(i, j)
    double scale = 1.0;     // (n-j)!/n! sign^j
    for (int j = 0; j <= i; ++j) {
      point += binomial * scale * jet[static_cast<std::size_t>(j)];
      binomial = binomial * (i - j) / (j + 1);
      scale *= sign / (n - j);
    }
    return point;
  };
  for (int i = 0; i < static_cast<int>(jet0.size()); ++i) b[i] = from_end(jet0, i, 1.0);
  for (int i = 0; i < static_cast<int>(jet1.size()); ++i) b[n - i] = from_end(jet1, i, -1.0);
  std::vector<double> knots(static_cast<std::size_t>(n) + 1, 0.0);
  knots.insert(knots.end(), static_cast<std::size_t>(n) + 1, 1.0);
  return BSplineCurve<Dim>(n, std::move(knots), std::move(b));
}

// The quintic Hermite basis: H0, H1, H2 carry value, first and second derivative at t = 0 and
// H3, H4, H5 the same at t = 1:
//   d^j H_k / dt^j (0) = [k == j],   d^j H_k / dt^j (1) = [k == j + 3],   j = 0, 1, 2.
inline constexpr int kQuinticHermiteCount = 6;

// d^order H_index / dt^order at t, for index 0..5 and order >= 0 (zero beyond order 5), from
// the monomial coefficients. Throws InputError for an index outside 0..5 or a negative order.
double quintic_hermite(int index, int order, double t);

// H_index as a degree-5 Bezier scalar curve on [0, 1]: hermite_bezier of its end jets, control
// values as listed by scripts/derivations/appendix_e_and_quintic_hermite.py.
ScalarCurve quintic_hermite_bezier(int index);

}  // namespace meshspline::spline
