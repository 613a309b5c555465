#pragma once
// Two-point Hermite interpolation by a clamped B-spline with the interior knots 1/3 and 2/3 of
// seed 000 Appendix E, for end jets of any length: m + 1 derivatives at each end give degree
// 2m - 1 and 2m + 2 control points (m = 2 is the paper's operator BSpline, the cubic). At the
// simple interior knots the curve is C^(2m-2), so the Coons patches built from I (m = 4),
// T (m = 3), E and the scalar functions (m = 2) stay C2 across the knot lines.
#include <Eigen/Core>
#include <Eigen/LU>
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "meshspline/bspline_curve.hpp"
#include "meshspline/error.hpp"
#include "spline/basis.hpp"

namespace meshspline::coons {

// The knots of the Hermite spline of order m (degree 2m - 1, interior knots 1/3 and 2/3).
inline std::vector<double> hermite_spline_knots(int m) {
  const int degree = 2 * m - 1;
  std::vector<double> knots(static_cast<std::size_t>(degree) + 1, 0.0);
  // 1 - 2/3 rather than 1/3, so that the reversed curve (t -> 1 - t) has the same knots.
  knots.push_back(1.0 - 2.0 / 3.0);
  knots.push_back(2.0 / 3.0);
  knots.insert(knots.end(), static_cast<std::size_t>(degree) + 1, 1.0);
  return knots;
}

// The inverse of the matrix whose rows are the derivatives 0..m at t = 0, then at t = 1, of the
// basis functions: it takes the two end jets to the control points. One per m, computed once.
inline const Eigen::MatrixXd& hermite_spline_inverse(int m) {
  constexpr int kMaxOrder = (spline::kMaxDegree + 1) / 2;
  static const std::array<Eigen::MatrixXd, kMaxOrder + 1> inverses = [] {
    std::array<Eigen::MatrixXd, kMaxOrder + 1> result;
    for (int order = 1; order <= kMaxOrder; ++order) {
      const int degree = 2 * order - 1;
      const int count = 2 * order + 2;
      const std::vector<double> knots = hermite_spline_knots(order);
      Eigen::MatrixXd matrix = Eigen::MatrixXd::Zero(count, count);
      const auto add_rows = [&](double t, int span, int first_row) {
        const spline::BasisDerivatives ders =
            spline::basis_function_derivatives(knots, degree, span, t, order);
        for (int k = 0; k <= order; ++k) {
          for (int j = 0; j <= degree; ++j) matrix(first_row + k, span - degree + j) = ders[k][j];
        }
      };
      add_rows(0.0, degree, 0);
      add_rows(1.0, count - 1, order + 1);
      result[static_cast<std::size_t>(order)] = matrix.fullPivLu().inverse();
    }
    return result;
  }();
  return inverses[static_cast<std::size_t>(m)];
}

// d^j c / dt^j (0) = jet0[j] and d^j c / dt^j (1) = jet1[j], j = 0..m (plain derivatives).
// Throws InputError unless both jets have the same length m + 1 >= 2.
template <int Dim>
BSplineCurve<Dim> hermite_spline(const std::vector<Eigen::Matrix<double, Dim, 1>>& jet0,
                                 const std::vector<Eigen::Matrix<double, Dim, 1>>& jet1) {
  const int m = static_cast<int>(jet0.size()) - 1;
  if (m < 1 || jet1.size() != jet0.size() || 2 * m - 1 > spline::kMaxDegree) {
    throw InputError("Hermite spline: end jets of " + std::to_string(jet0.size()) + " and " +
                     std::to_string(jet1.size()) + " derivatives; both need the same length 2.." +
                     std::to_string((spline::kMaxDegree + 3) / 2));
  }
  const int count = 2 * m + 2;
  Eigen::Matrix<double, Eigen::Dynamic, Dim> rhs(count, Dim);
  for (int k = 0; k <= m; ++k) {
    rhs.row(k) = jet0[static_cast<std::size_t>(k)].transpose();
    rhs.row(m + 1 + k) = jet1[static_cast<std::size_t>(k)].transpose();
  }
  const Eigen::Matrix<double, Eigen::Dynamic, Dim> points = hermite_spline_inverse(m) * rhs;
  std::vector<Eigen::Matrix<double, Dim, 1>> control_points(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) control_points[i] = points.row(i).transpose();
  return BSplineCurve<Dim>(2 * m - 1, hermite_spline_knots(m), std::move(control_points));
}

}  // namespace meshspline::coons
