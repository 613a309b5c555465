#include "meshspline/bspline_surface.hpp"

#include <algorithm>
#include <string>
#include <utility>

#include "meshspline/error.hpp"
#include "spline/basis.hpp"
#include "spline/knot_vector.hpp"

namespace meshspline {

BSplineSurface::BSplineSurface(int degree_u, int degree_v, std::vector<double> knots_u,
                               std::vector<double> knots_v, int count_u, int count_v,
                               std::vector<Eigen::Vector3d> control_points)
    : degree_u_(degree_u),
      degree_v_(degree_v),
      knots_u_(std::move(knots_u)),
      knots_v_(std::move(knots_v)),
      count_u_(count_u),
      count_v_(count_v),
      control_points_(std::move(control_points)) {
  if (count_u_ < 1 || count_v_ < 1) {
    throw InputError("B-spline surface: control net " + std::to_string(count_u_) + " x " +
                     std::to_string(count_v_) + " is empty");
  }
  spline::validate_knot_vector(knots_u_, degree_u_, static_cast<std::size_t>(count_u_),
                               "B-spline surface, u direction");
  spline::validate_knot_vector(knots_v_, degree_v_, static_cast<std::size_t>(count_v_),
                               "B-spline surface, v direction");
  const auto expected = static_cast<std::size_t>(count_u_) * static_cast<std::size_t>(count_v_);
  if (control_points_.size() != expected) {
    throw InputError("B-spline surface: " + std::to_string(control_points_.size()) +
                     " control points given, but the net " + std::to_string(count_u_) + " x " +
                     std::to_string(count_v_) + " needs " + std::to_string(expected));
  }
  for (std::size_t k = 0; k < control_points_.size(); ++k) {
    if (!control_points_[k].allFinite()) {
      const std::size_t cv = static_cast<std::size_t>(count_v_);
      throw InputError("B-spline surface: control point (" + std::to_string(k / cv) + ", " +
                       std::to_string(k % cv) + ") is not finite");
    }
  }
}

double BSplineSurface::u_start() const {
  return knots_u_[static_cast<std::size_t>(degree_u_)];
}
double BSplineSurface::u_end() const {
  return knots_u_[static_cast<std::size_t>(count_u_)];
}
double BSplineSurface::v_start() const {
  return knots_v_[static_cast<std::size_t>(degree_v_)];
}
double BSplineSurface::v_end() const {
  return knots_v_[static_cast<std::size_t>(count_v_)];
}

Eigen::Vector3d BSplineSurface::evaluate(double u, double v) const {
  const int span_u = spline::find_span(knots_u_, degree_u_, u);
  const int span_v = spline::find_span(knots_v_, degree_v_, v);
  const spline::BasisValues basis_u = spline::basis_functions(knots_u_, degree_u_, span_u, u);
  const spline::BasisValues basis_v = spline::basis_functions(knots_v_, degree_v_, span_v, v);
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  for (int r = 0; r <= degree_u_; ++r) {
    Eigen::Vector3d row = Eigen::Vector3d::Zero();
    for (int s = 0; s <= degree_v_; ++s) {
      row += basis_v[s] * control_point(span_u - degree_u_ + r, span_v - degree_v_ + s);
    }
    point += basis_u[r] * row;
  }
  return point;
}

SurfacePartials BSplineSurface::derivatives(double u, double v, int order_u, int order_v,
                                            KnotSide side_u, KnotSide side_v) const {
  constexpr int kMaxOrder = SurfacePartials::kMaxOrder;
  if (order_u < 0 || order_u > kMaxOrder || order_v < 0 || order_v > kMaxOrder) {
    throw InputError("B-spline surface: derivative orders (" + std::to_string(order_u) + ", " +
                     std::to_string(order_v) + ") must lie in 0.." + std::to_string(kMaxOrder));
  }
  SurfacePartials result;
  for (auto& row : result.partials) row.fill(Eigen::Vector3d::Zero());

  const int span_u = spline::find_span(knots_u_, degree_u_, u, side_u);
  const int span_v = spline::find_span(knots_v_, degree_v_, v, side_v);
  const int nonzero_u = std::min(order_u, degree_u_);
  const int nonzero_v = std::min(order_v, degree_v_);
  const spline::BasisDerivatives ders_u =
      spline::basis_function_derivatives(knots_u_, degree_u_, span_u, u, nonzero_u);
  const spline::BasisDerivatives ders_v =
      spline::basis_function_derivatives(knots_v_, degree_v_, span_v, v, nonzero_v);
  // Piegl & Tiller A3.6: contract over u first, then over v, from the first to the last basis
  // function with a nonzero value or derivative (at a clamped end most are exactly zero, and
  // leaving them out leaves every sum as it was).
  const auto nonzero_range = [](const spline::BasisDerivatives& ders, int degree, int order) {
    const auto used = [&](int j) {
      for (int k = 0; k <= order; ++k) {
        if (ders[k][j] != 0.0) return true;
      }
      return false;
    };
    int first = 0, last = degree;
    while (first < last && !used(first)) ++first;
    while (last > first && !used(last)) --last;
    return std::pair(first, last);
  };
  const auto [first_u, last_u] = nonzero_range(ders_u, degree_u_, nonzero_u);
  const auto [first_v, last_v] = nonzero_range(ders_v, degree_v_, nonzero_v);
  // The control points relative to the one of the largest weight, the basis functions summing
  // to one: the derivatives of a patch far from the origin then keep the digits its offset would
  // take (moved 1e6 away, a g2 torus measured G1 4e-8 rad instead of 6e-9), and at a corner, whose
  // weight is one, the point is the corner's control point exactly.
  const auto heaviest = [](const spline::BasisDerivatives& ders, int first, int last) {
    int at = first;
    for (int j = first; j <= last; ++j) {
      if (ders[0][j] > ders[0][at]) at = j;
    }
    return at;
  };
  const Eigen::Vector3d reference =
      control_point(span_u - degree_u_ + heaviest(ders_u, first_u, last_u),
                    span_v - degree_v_ + heaviest(ders_v, first_v, last_v));
  std::array<Eigen::Vector3d, spline::kMaxDegree + 1> temp;
  for (int k = 0; k <= nonzero_u; ++k) {
    for (int s = first_v; s <= last_v; ++s) {
      temp[s] = Eigen::Vector3d::Zero();
      for (int r = first_u; r <= last_u; ++r) {
        temp[s] += ders_u[k][r] *
                   (control_point(span_u - degree_u_ + r, span_v - degree_v_ + s) - reference);
      }
    }
    for (int l = 0; l <= nonzero_v; ++l) {
      Eigen::Vector3d partial = Eigen::Vector3d::Zero();
      for (int s = first_v; s <= last_v; ++s) partial += ders_v[l][s] * temp[s];
      result.partials[k][l] = partial;
    }
  }
  result.partials[0][0] += reference;
  return result;
}

}  // namespace meshspline
