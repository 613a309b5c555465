#pragma once
// The derivative data the Clough-Tocher interpolant needs at the sites when the input gives
// only positions. Not Renka's estimator (which the paper used): a local weighted least-squares
// quadratic fit, the classic choice.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "meshspline/clough_tocher_interpolant.hpp"

namespace meshspline::clough_tocher {

inline constexpr const char* kGradientEstimator =
    "weighted least-squares quadratic fit, 12 nearest sites";

// Height field z = f(x, y): at each site, f - f_i ~ g . d + d^T H d / 2 fitted to its 12
// nearest sites (fewer if there are fewer) with weights ((R - r) / (R r))^2, r the
// distance, R 1.1 times the largest of them (as in Renka's Shepard weights); the value at
// the site itself is kept exact. With fewer than 5 usable neighbours (or ones on a conic)
// the fit is linear (g only); with fewer than 2 the gradient is 0. Exact for quadratics.
// The nearest sites are found along the edges of `delaunay`, the Delaunay triangulation of
// the sites (Renka's GETNP search; of equally near sites the lower index is taken); a site in
// no triangle gets gradient 0. The sites are visited in `order` (a permutation of them, or
// empty for their input order): a spatially coherent order is faster on many sites, the
// result is the same. Throws InputError if a triangle's vertex index is out of range, the
// sizes differ or `order` is not a permutation.
std::vector<Eigen::Vector2d> estimate_gradients(const std::vector<Eigen::Vector2d>& sites,
                                                const std::vector<double>& values,
                                                const std::vector<Triangle>& delaunay,
                                                const std::vector<int>& order = {});

// The same gradients, bit for bit (on sites whose Delaunay triangulation holds every site),
// without a triangulation: the nearest sites come from a uniform grid of cells (about two
// sites per cell, searched in rings around the site's own), so this can run beside the
// Delaunay triangulation of the sites. A site whose search would look at more than 768 sites
// (strongly clustered input) gets them from GETNP on the Delaunay triangulation, computed here
// for those. Throws InputError if the sizes differ or a site is not finite.
std::vector<Eigen::Vector2d> estimate_gradients(const std::vector<Eigen::Vector2d>& sites,
                                                const std::vector<double>& values);

// Unit normal per vertex of a triangulated surface: the angle-weighted mean of the normals
// of its triangles. Throws InputError if a vertex's weighted normals cancel out.
std::vector<Eigen::Vector3d> vertex_normals(const std::vector<Eigen::Vector3d>& points,
                                            const std::vector<Triangle>& triangles);

// The derivative of the coordinate functions x, y, z on the surface at a vertex with normal
// n: each coordinate's gradient on the tangent plane, i.e. the rows of I - n n^T. Along an
// edge vector r the derivative is r projected onto the tangent plane.
Eigen::Matrix3d tangent_projection(const Eigen::Vector3d& n);

}  // namespace meshspline::clough_tocher
