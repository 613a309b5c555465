#pragma once
// Bezier curves: Bernstein form on a parameter interval [start, end], evaluated with de
// Casteljau's algorithm (The NURBS Book A1.5); derivatives from the forward differences of
// the control points (eq. 1.9: C^(k) = p!/(p-k)! sum Delta^k P_i B_{i,p-k}).
#include <Eigen/Core>
#include <algorithm>
#include <span>
#include <vector>

#include "meshspline/bspline_curve.hpp"

namespace meshspline::spline {

// sum_i points[i] B_{i,p}(s), p = points.size() - 1, by de Casteljau's algorithm in the
// caller's work buffer (no allocation once it is large enough). Precondition: points is not
// empty.
template <class Point>
Point de_casteljau(std::span<const Point> points, double s, std::vector<Point>& work) {
  work.assign(points.begin(), points.end());
  const int n = static_cast<int>(points.size()) - 1;
  for (int r = 1; r <= n; ++r) {
    for (int i = 0; i <= n - r; ++i) work[i] = (1.0 - s) * work[i] + s * work[i + 1];
  }
  return work[0];
}

// d/ds of sum_i points[i] B_{i,p}(s), p = points.size() - 1 (zero when p = 0): p times de
// Casteljau's algorithm on the first differences, in the caller's buffers; the bits of
// bernstein_derivatives(points, s, 1)[1]. Precondition: points is not empty.
template <class Point>
Point bernstein_first_derivative(std::span<const Point> points, double s,
                                 std::vector<Point>& differences, std::vector<Point>& work) {
  const int p = static_cast<int>(points.size()) - 1;
  if (p == 0) return points[0] * 0.0;
  differences.resize(static_cast<std::size_t>(p));
  for (int i = 0; i < p; ++i) differences[i] = points[i + 1] - points[i];
  return static_cast<double>(p) * de_casteljau(std::span<const Point>(differences), s, work);
}

// d^k/ds^k of sum_i points[i] B_{i,p}(s), p = points.size() - 1, for k = 0..order (zero beyond
// p). Precondition: points is not empty.
template <class Point>
std::vector<Point> bernstein_derivatives(std::span<const Point> points, double s, int order) {
  const int p = static_cast<int>(points.size()) - 1;
  const Point zero = points[0] * 0.0;
  std::vector<Point> result(static_cast<std::size_t>(order) + 1, zero);
  std::vector<Point> differences(points.begin(), points.end());
  std::vector<Point> work;
  double factor = 1.0;
  for (int k = 0; k <= std::min(order, p); ++k) {
    const int n = p - k;
    result[static_cast<std::size_t>(k)] =
        factor * de_casteljau(std::span<const Point>(differences).first(n + 1), s, work);
    for (int i = 0; i < n; ++i) differences[i] = differences[i + 1] - differences[i];
    factor *= n;
  }
  return result;
}

template <int Dim>
class BezierCurve {
 public:
  using Point = Eigen::Matrix<double, Dim, 1>;

  BezierCurve() = default;
  // Degree control_points.size() - 1 on [start, end]. Throws InputError unless there is at
  // least one control point, all are finite, and start < end are finite.
  explicit BezierCurve(std::vector<Point> control_points, double start = 0.0, double end = 1.0);

  int degree() const { return static_cast<int>(control_points_.size()) - 1; }
  const std::vector<Point>& control_points() const { return control_points_; }
  double start() const { return start_; }
  double end() const { return end_; }

  Point evaluate(double t) const;
  // derivatives(t, k)[j] = d^j C / dt^j for j = 0..k (zero beyond the degree).
  std::vector<Point> derivatives(double t, int order) const;

 private:
  std::vector<Point> control_points_;
  double start_ = 0.0;
  double end_ = 1.0;
};

// The same curve as a one-span B-spline with knots start x (p+1), end x (p+1).
template <int Dim>
BSplineCurve<Dim> to_bspline(const BezierCurve<Dim>& curve);

}  // namespace meshspline::spline
