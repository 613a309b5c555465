#pragma once
// Triangulations for the Clough-Tocher interpolant: Delaunay (CGAL) of points in the plane,
// and the data-dependent triangulation of Sharma & Sha 2008, Algorithm 2: swap edges while
// the interpolant's thin-plate energy drops (Lawson's local optimization procedure with an
// energy criterion instead of the circle test).
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "meshspline/clough_tocher_interpolant.hpp"

namespace meshspline::clough_tocher {

// Counter-clockwise triangles of the Delaunay triangulation of the sites (CGAL), each
// starting at its smallest index, sorted. Of four or more co-circular sites CGAL's
// deterministic choice is kept. Hull triangles of nearly zero area (area < 1e-10 times the
// longest edge squared: sites collinear up to rounding) are dropped. Throws InputError naming two
// sites that coincide, or if all sites are collinear.
std::vector<Triangle> delaunay_triangulation(const std::vector<Eigen::Vector2d>& sites);

// The triangles flipped where needed so that every edge shared by two triangles is
// traversed in opposite directions (given triangle strips alternate). Throws InputError if
// an edge has more than two triangles or the surface is not orientable.
std::vector<Triangle> consistently_oriented(std::vector<Triangle> triangles);

// Two triangles (a, b, c) and (b, a, d) share edge (a, b); a swap replaces them with
// (c, a, d) and (d, b, c).
struct SwapTest {
  // Energy of one triangle of the current data.
  std::function<double(const Triangle&)> energy;
  // Whether the swapped pair is a valid replacement (e.g. both counter-clockwise).
  std::function<bool(const Triangle&, const Triangle&)> allowed;
};

struct SwapStatistics {
  double initial_energy = 0.0;
  double final_energy = 0.0;
  int passes = 0;
  int swaps = 0;
  bool converged = false;  // a full pass found no swap (else max_passes was reached)
};

// Algorithm 2's edge swaps. A swap is made only if it lowers the energy of the two
// triangles by more than relative_decrease times their energy (plus an absolute 1e-300),
// so the total energy strictly decreases and no configuration repeats: the loop ends.
// Edges are visited in sorted order, pass after pass, until a pass makes no swap or
// max_passes passes are done. Throws InputError if an edge is shared by more than two
// triangles or two triangles sharing an edge are oriented inconsistently.
SwapStatistics swap_edges_for_energy(std::vector<Triangle>& triangles, const SwapTest& test,
                                     double relative_decrease = 1e-9, int max_passes = 1000);

}  // namespace meshspline::clough_tocher
