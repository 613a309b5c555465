#pragma once
// Test helpers: random curves and the largest difference between two curves' derivatives.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <vector>

#include "meshspline/bspline_curve.hpp"
#include "spline/polynomial_blossom.hpp"

namespace meshspline::spline::testing {

template <int Dim>
BSplineCurve<Dim> random_curve(int degree, std::vector<double> knots, std::mt19937& rng) {
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  std::vector<typename BSplineCurve<Dim>::Point> points(knots.size() -
                                                        static_cast<std::size_t>(degree) - 1);
  for (auto& point : points) {
    for (int c = 0; c < Dim; ++c) point[c] = coordinate(rng);
  }
  return BSplineCurve<Dim>(degree, std::move(knots), std::move(points));
}

// A space curve whose three coordinates are the given polynomials, in the B-spline basis on
// `knots` (Marsden coefficients, see polynomial_blossom.hpp).
inline BSplineCurve<3> polynomial_curve(const std::array<Polynomial, 3>& xyz, int degree,
                                        const std::vector<double>& knots) {
  std::array<std::vector<double>, 3> coefficients;
  for (int c = 0; c < 3; ++c) coefficients[c] = bspline_coefficients(xyz[c], knots, degree);
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < coefficients[0].size(); ++i) {
    points.emplace_back(coefficients[0][i], coefficients[1][i], coefficients[2][i]);
  }
  return BSplineCurve<3>(degree, knots, points);
}

// Random parameters in the domain, the domain ends and every knot of both curves inside it.
template <int Dim>
std::vector<double> comparison_parameters(const BSplineCurve<Dim>& a, const BSplineCurve<Dim>& b,
                                          int random_count, std::mt19937& rng) {
  std::vector<double> parameters = {a.domain_start(), a.domain_end()};
  std::uniform_real_distribution<double> inside(a.domain_start(), a.domain_end());
  for (int s = 0; s < random_count; ++s) parameters.push_back(inside(rng));
  for (const auto* curve : {&a, &b}) {
    for (double knot : curve->knots()) {
      if (knot >= a.domain_start() && knot <= a.domain_end()) parameters.push_back(knot);
    }
  }
  return parameters;
}

// Size of the rounding error in d^k C: up to p!/(p-k)! max|P| / h_min^k, h_min the shortest
// non-empty span (the k-th derivative combines k-th differences of control points over spans).
template <int Dim>
double derivative_rounding_scale(const BSplineCurve<Dim>& curve, int k) {
  const int p = curve.degree();
  if (k > p) return 0.0;
  const auto& knots = curve.knots();
  double shortest = curve.domain_end() - curve.domain_start();
  for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
    if (knots[i + 1] > knots[i]) shortest = std::min(shortest, knots[i + 1] - knots[i]);
  }
  double largest = 0.0;
  for (const auto& point : curve.control_points()) {
    largest = std::max(largest, point.cwiseAbs().maxCoeff());
  }
  double scale = largest;
  for (int i = 0; i < k; ++i) scale *= (p - i) / shortest;
  return scale;
}

// max over parameters, both knot sides and orders 0..order of |a^(k) - b^(k)| divided by
// 1 + |a^(k)| + the rounding scales of both curves.
template <int Dim>
double max_relative_difference(const BSplineCurve<Dim>& a, const BSplineCurve<Dim>& b,
                               const std::vector<double>& parameters, int order) {
  double largest = 0.0;
  for (double t : parameters) {
    for (KnotSide side : {KnotSide::kRight, KnotSide::kLeft}) {
      const auto da = a.derivatives(t, order, side);
      const auto db = b.derivatives(t, order, side);
      for (int k = 0; k <= order; ++k) {
        const double scale =
            1.0 + da[k].norm() + derivative_rounding_scale(a, k) + derivative_rounding_scale(b, k);
        largest = std::max(largest, (da[k] - db[k]).norm() / scale);
      }
    }
  }
  return largest;
}

}  // namespace meshspline::spline::testing
