#pragma once
// A surface's partials on a tensor grid of parameters, the basis functions computed once per
// grid line (and shared by patches with the same knots) and the control points contracted along u
// once per u (Piegl & Tiller A3.6 split over the grid).
#include <Eigen/Core>
#include <array>
#include <span>
#include <vector>

#include "meshspline/bspline_surface.hpp"

namespace meshspline::spline {

// Where grid_partials writes S, S_u, S_v, S_uu, S_uv, S_vv, in that order; each an array of
// us.size() * vs.size() points, or null above the order asked for.
using GridPartials = std::array<Eigen::Vector3d*, 6>;

// The basis functions of one direction and their derivatives up to `order` (at most 2) at each
// of a list of parameters, on the knot span to the right of the parameter (the last span at the
// domain's end). Patches with the same knots and degree share it.
struct GridBasis {
  std::vector<double> knots;
  int degree = 0;
  int order = 0;
  std::vector<int> span;        // per parameter
  std::vector<double> weights;  // parameter a, derivative k, function r at
                                // (a (order + 1) + k) (degree + 1) + r; zero for k > degree
  double weight(std::size_t a, int k, int r) const {
    return weights[(a * (order + 1) + k) * (degree + 1) + r];
  }
};

GridBasis grid_basis(const std::vector<double>& knots, int degree, std::span<const double> ts,
                     int order);

// The partials of order 0 to u.order (= v.order) at (u's i-th parameter, v's j-th), at index
// i (number of v's parameters) + j of each array; u and v the bases of the surface's knots.
void grid_partials(const BSplineSurface& surface, const GridBasis& u, const GridBasis& v,
                   const GridPartials& out);

// The same with the bases computed for this surface.
void grid_partials(const BSplineSurface& surface, std::span<const double> us,
                   std::span<const double> vs, int order, const GridPartials& out);

}  // namespace meshspline::spline
