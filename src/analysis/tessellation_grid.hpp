#pragma once
// A grid of points on a patch, fine enough that its triangles (two per cell) lie within a
// given distance of the surface everywhere, with every knot line on a grid line.
//
// On one cell of size du x dv the linear interpolant of a triangle's corners misses the surface
// by at most (M_uu du^2 + 2 M_uv du dv + M_vv dv^2) / 2 (Taylor's theorem with the integral
// remainder at each corner, weighted by the barycentric coordinates, whose first-order terms
// cancel), M being bounds of |S_uu|, |S_uv|, |S_vv| on the knot span. Those bounds are the
// largest control points of the derivative surfaces over the span (The NURBS Book eq. 3.8 applied
// twice; convex hull property), so the grid is within the tolerance, not just probably so.
#include <Eigen/Core>
#include <vector>

#include "meshspline/bspline_surface.hpp"

namespace meshspline::analysis {

struct TessellationGrid {
  std::vector<double> u;  // ascending; every knot of the domain is one of them
  std::vector<double> v;
  std::vector<Eigen::Vector3d> points;  // points[i * v.size() + j] = S(u[i], v[j])
  bool capped = false;  // a knot span needed more than the cap; the grid is coarser there

  const Eigen::Vector3d& point(std::size_t i, std::size_t j) const {
    return points[i * v.size() + j];
  }
};

// Segments per knot span: the fewest (at least 1, at most max_segments_per_span) that keep each
// of the three terms above below tolerance / 2, so their sum is at most tolerance. tolerance > 0.
TessellationGrid tessellation_grid(const BSplineSurface& surface, double tolerance,
                                   int max_segments_per_span);

}  // namespace meshspline::analysis
