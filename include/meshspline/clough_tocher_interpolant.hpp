#pragma once
// A C1 piecewise cubic interpolant on a triangulation: one Clough-Tocher split per triangle
// (clough_tocher.hpp) from values and gradients at the vertices. The vertices ("sites") lie
// in R^3; a height field z = f(x, y) has its sites at (x, y, 0).
//  - T = double: a scalar field with a gradient in R^3 per vertex (use (a) of seed 002).
//  - T = Eigen::Vector3d: a surface in R^3, each coordinate a scalar field; the "gradient"
//    of the three coordinates is a 3x3 matrix whose rows are the coordinates' gradients
//    (use (b)).
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

#include "meshspline/clough_tocher.hpp"

namespace meshspline::clough_tocher {

using Triangle = std::array<int, 3>;

template <class T>
struct GradientOf;
template <>
struct GradientOf<double> {
  using type = Eigen::Vector3d;
};
template <>
struct GradientOf<Eigen::Vector3d> {
  using type = Eigen::Matrix3d;
};
template <class T>
using Gradient = typename GradientOf<T>::type;

template <class T>
class CloughTocherInterpolant {
 public:
  // Throws InputError if the sizes differ, a triangle index is out of range, a triangle
  // repeats a vertex or has zero area, or a value or gradient is not finite.
  CloughTocherInterpolant(std::vector<Eigen::Vector3d> sites, std::vector<T> values,
                          std::vector<Gradient<T>> gradients, std::vector<Triangle> triangles);

  const std::vector<Eigen::Vector3d>& sites() const { return sites_; }
  const std::vector<T>& values() const { return values_; }
  const std::vector<Gradient<T>>& gradients() const { return gradients_; }
  const std::vector<Triangle>& triangles() const { return triangles_; }
  std::array<Eigen::Vector3d, 3> corners(std::size_t t) const;
  const CloughTocherNet<T>& net(std::size_t t) const { return nets_[t]; }

  // At the point with barycentric coordinates `barycentric` in triangle t: the value and
  // its derivative in the triangle's plane (a vector in R^3 for a scalar field, the 3x3
  // Jacobian for a surface: it maps a domain displacement to the surface displacement).
  T value(std::size_t t, const Eigen::Vector3d& barycentric) const;
  Gradient<T> gradient(std::size_t t, const Eigen::Vector3d& barycentric) const;

  // Thin-plate energy (Poisson ratio 0, Eq. (3)) of triangle t's three cubic pieces, and
  // the sum over all triangles.
  double energy(std::size_t t) const;
  double energy() const;

 private:
  std::vector<Eigen::Vector3d> sites_;
  std::vector<T> values_;
  std::vector<Gradient<T>> gradients_;
  std::vector<Triangle> triangles_;
  std::vector<CloughTocherNet<T>> nets_;
};

using ScalarInterpolant = CloughTocherInterpolant<double>;
using SurfaceInterpolant = CloughTocherInterpolant<Eigen::Vector3d>;

// Theorem 1 for one triangle (a, b, c) of sites with the data given there.
template <class T>
CloughTocherNet<T> triangle_net(const std::array<Eigen::Vector3d, 3>& corners,
                                const std::array<T, 3>& values,
                                const std::array<Gradient<T>, 3>& gradients);

// Which of the three pieces contains the point, and its barycentric coordinates there
// (piece k = sub_triangle(corners, k)).
struct PieceCoordinates {
  int piece;
  Eigen::Vector3d barycentric;
};
PieceCoordinates piece_coordinates(const Eigen::Vector3d& macro_barycentric);

}  // namespace meshspline::clough_tocher
