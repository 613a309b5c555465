#include "spline/coefficient_spline.hpp"

#include "spline/basis.hpp"

namespace meshspline::spline {

Eigen::RowVectorXd evaluate(const CoefficientSpline& spline, double t, KnotSide side) {
  const int span = find_span(spline.knots, spline.degree, t, side);
  const BasisValues basis = basis_functions(spline.knots, spline.degree, span, t);
  Eigen::RowVectorXd value = Eigen::RowVectorXd::Zero(spline.coefficients.cols());
  for (int j = 0; j <= spline.degree; ++j) {
    value += basis[j] * spline.coefficients.row(span - spline.degree + j);
  }
  return value;
}

template <int Dim>
CoefficientSpline to_coefficient_spline(const BSplineCurve<Dim>& curve) {
  CoefficientSpline spline{curve.degree(), curve.knots(), {}};
  const auto& points = curve.control_points();
  spline.coefficients.resize(static_cast<Eigen::Index>(points.size()), Dim);
  for (std::size_t i = 0; i < points.size(); ++i) {
    spline.coefficients.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
  }
  return spline;
}

template <int Dim>
BSplineCurve<Dim> to_curve(const CoefficientSpline& spline) {
  std::vector<typename BSplineCurve<Dim>::Point> points(
      static_cast<std::size_t>(spline.coefficients.rows()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    points[i] = spline.coefficients.row(static_cast<Eigen::Index>(i)).transpose();
  }
  return BSplineCurve<Dim>(spline.degree, spline.knots, std::move(points));
}

CoefficientSpline to_coefficient_spline(const BSplineSurface& surface, Direction direction) {
  const bool along_u = direction == Direction::kU;
  const int rows = along_u ? surface.count_u() : surface.count_v();
  const int columns = along_u ? surface.count_v() : surface.count_u();
  CoefficientSpline spline{along_u ? surface.degree_u() : surface.degree_v(),
                           along_u ? surface.knots_u() : surface.knots_v(),
                           Eigen::MatrixXd(rows, 3 * columns)};
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      spline.coefficients.block<1, 3>(r, 3 * c) =
          (along_u ? surface.control_point(r, c) : surface.control_point(c, r)).transpose();
    }
  }
  return spline;
}

BSplineSurface to_surface(const CoefficientSpline& spline, Direction direction,
                          const BSplineSurface& other) {
  const bool along_u = direction == Direction::kU;
  const int rows = spline.count();
  const int columns = static_cast<int>(spline.coefficients.cols()) / 3;
  const int count_u = along_u ? rows : columns;
  const int count_v = along_u ? columns : rows;
  std::vector<Eigen::Vector3d> points(static_cast<std::size_t>(count_u * count_v));
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      const int i = along_u ? r : c;
      const int j = along_u ? c : r;
      points[static_cast<std::size_t>(i * count_v + j)] =
          spline.coefficients.block<1, 3>(r, 3 * c).transpose();
    }
  }
  if (along_u) {
    return BSplineSurface(spline.degree, other.degree_v(), spline.knots, other.knots_v(), count_u,
                          count_v, std::move(points));
  }
  return BSplineSurface(other.degree_u(), spline.degree, other.knots_u(), spline.knots, count_u,
                        count_v, std::move(points));
}

template CoefficientSpline to_coefficient_spline(const BSplineCurve<1>&);
template CoefficientSpline to_coefficient_spline(const BSplineCurve<2>&);
template CoefficientSpline to_coefficient_spline(const BSplineCurve<3>&);
template BSplineCurve<1> to_curve(const CoefficientSpline&);
template BSplineCurve<2> to_curve(const CoefficientSpline&);
template BSplineCurve<3> to_curve(const CoefficientSpline&);

}  // namespace meshspline::spline
