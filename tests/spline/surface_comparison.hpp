#pragma once
// Test helpers: random surfaces and the largest difference between two surfaces' partials.
#include <algorithm>
#include <random>
#include <vector>

#include "meshspline/bspline_surface.hpp"

namespace meshspline::spline::testing {

inline BSplineSurface random_surface(int degree_u, int degree_v, std::vector<double> knots_u,
                                     std::vector<double> knots_v, std::mt19937& rng) {
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  const int count_u = static_cast<int>(knots_u.size()) - degree_u - 1;
  const int count_v = static_cast<int>(knots_v.size()) - degree_v - 1;
  std::vector<Eigen::Vector3d> points(static_cast<std::size_t>(count_u * count_v));
  for (auto& point : points)
    point = Eigen::Vector3d(coordinate(rng), coordinate(rng), coordinate(rng));
  return BSplineSurface(degree_u, degree_v, std::move(knots_u), std::move(knots_v), count_u,
                        count_v, std::move(points));
}

inline double shortest_span(const std::vector<double>& knots) {
  double shortest = knots.back() - knots.front();
  for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
    if (knots[i + 1] > knots[i]) shortest = std::min(shortest, knots[i + 1] - knots[i]);
  }
  return shortest;
}

// Rounding to expect in a (k, l) partial: p!/(p-k)! / h_u^k * q!/(q-l)! / h_v^l * max|P|
// (a partial combines k-th and l-th differences of control points over spans).
inline double partial_rounding_scale(const BSplineSurface& surface, int k, int l) {
  if (k > surface.degree_u() || l > surface.degree_v()) return 0.0;
  double scale = 0.0;
  for (const auto& point : surface.control_points()) {
    scale = std::max(scale, point.cwiseAbs().maxCoeff());
  }
  for (int i = 0; i < k; ++i) scale *= (surface.degree_u() - i) / shortest_span(surface.knots_u());
  for (int i = 0; i < l; ++i) scale *= (surface.degree_v() - i) / shortest_span(surface.knots_v());
  return scale;
}

// Random parameters plus every knot of a inside the domain (both directions), paired.
inline std::vector<std::pair<double, double>> comparison_parameters(const BSplineSurface& a,
                                                                    int random_count,
                                                                    std::mt19937& rng) {
  std::uniform_real_distribution<double> in_u(a.u_start(), a.u_end());
  std::uniform_real_distribution<double> in_v(a.v_start(), a.v_end());
  std::vector<std::pair<double, double>> parameters = {{a.u_start(), a.v_start()},
                                                       {a.u_end(), a.v_end()}};
  for (int s = 0; s < random_count; ++s) parameters.emplace_back(in_u(rng), in_v(rng));
  for (double u : a.knots_u()) {
    if (u >= a.u_start() && u <= a.u_end()) parameters.emplace_back(u, in_v(rng));
  }
  for (double v : a.knots_v()) {
    if (v >= a.v_start() && v <= a.v_end()) parameters.emplace_back(in_u(rng), v);
  }
  return parameters;
}

// max over parameters, both knot sides and partials (k, l) <= (order, order) of
// |a_kl - b_kl| / (1 + |a_kl| + rounding scales of both).
inline double max_relative_difference(const BSplineSurface& a, const BSplineSurface& b,
                                      const std::vector<std::pair<double, double>>& parameters,
                                      int order) {
  double largest = 0.0;
  for (const auto& [u, v] : parameters) {
    for (KnotSide side : {KnotSide::kRight, KnotSide::kLeft}) {
      const SurfacePartials pa = a.derivatives(u, v, order, order, side, side);
      const SurfacePartials pb = b.derivatives(u, v, order, order, side, side);
      for (int k = 0; k <= order; ++k) {
        for (int l = 0; l <= order; ++l) {
          const double scale = 1.0 + pa(k, l).norm() + partial_rounding_scale(a, k, l) +
                               partial_rounding_scale(b, k, l);
          largest = std::max(largest, (pa(k, l) - pb(k, l)).norm() / scale);
        }
      }
    }
  }
  return largest;
}

}  // namespace meshspline::spline::testing
