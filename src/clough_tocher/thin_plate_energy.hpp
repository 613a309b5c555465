#pragma once
// Thin-plate bending energy with Poisson ratio 0 of one cubic piece,
//   integral over the triangle of f_xx^2 + 2 f_xy^2 + f_yy^2
// (Sharma & Sha 2008, Eq. (3)), exactly, as a quadratic form in its 10 Bernstein-Bezier
// coefficients (Eq. (4); Quak & Schumaker). The derivatives are taken in the triangle's own
// plane, so the triangle may lie anywhere in R^3.
#include <Eigen/Core>
#include <array>

#include "meshspline/clough_tocher.hpp"

namespace meshspline::clough_tocher {

double thin_plate_energy(const std::array<Eigen::Vector3d, 3>& triangle, const CubicNet<double>& b);

// Sum over the coordinates of a vector-valued piece (a parametric surface).
double thin_plate_energy(const std::array<Eigen::Vector3d, 3>& triangle,
                         const CubicNet<Eigen::Vector3d>& b);

}  // namespace meshspline::clough_tocher
