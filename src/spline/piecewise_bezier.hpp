#pragma once
// A spline as its polynomial pieces, each in Bernstein form on its own interval (The NURBS Book
// Sec. 5.4), with the order of continuity known at each break. Products and degree elevation
// are closed-form operations on the Bezier points of each piece (Farin, "Curves and Surfaces
// for CAGD" Sec. 5.1, 6.9), so they are exact without collocation.
// Conversion from and to B-spline form is by blossoming (Ramshaw): the B-spline coefficient of
// N_i is the blossom of any polynomial piece in its support at the knots t_(i+1)..t_(i+p), and
// the Bezier points of the piece on [a, b] are the spline's blossom at (a^(p-k), b^k).
#include <Eigen/Core>
#include <limits>
#include <vector>

#include "meshspline/bspline_curve.hpp"
#include "spline/coefficient_spline.hpp"

namespace meshspline::spline {

// Continuity at a break where the pieces are parts of one polynomial (no knot needed).
inline constexpr int kSmoothBreak = std::numeric_limits<int>::max();

struct PiecewiseBezier {
  int degree = 0;
  std::vector<double> breaks;  // b_0 < b_1 < ... < b_n: piece j is [b_j, b_(j+1)]
  // smoothness[j - 1]: the spline is C^smoothness at the interior break b_j (kSmoothBreak:
  // one polynomial across it; -1: discontinuous).
  std::vector<int> smoothness;
  Eigen::MatrixXd points;  // row j (degree + 1) + k: Bezier point k of piece j

  int piece_count() const { return static_cast<int>(breaks.size()) - 1; }
  auto piece(int j) const { return points.middleRows(j * (degree + 1), degree + 1); }
  auto piece(int j) { return points.middleRows(j * (degree + 1), degree + 1); }
};

// The pieces on the non-empty spans of the domain (clamped or not).
PiecewiseBezier to_piecewise_bezier(const CoefficientSpline& spline);

// The B-spline of the pieces in the clamped space of their degree with the interior breaks as
// knots of multiplicity degree - smoothness (none where the smoothness is at least the degree).
CoefficientSpline to_coefficient_spline(const PiecewiseBezier& spline);
// The knots of that space.
std::vector<double> bspline_knots(const PiecewiseBezier& spline);
// The coefficients in a given space (degree and clamped knots on the same domain). Precondition:
// the space contains the spline (every break where the spline is not C^degree is a knot of
// multiplicity at least degree - smoothness) and spline.degree == degree. Each coefficient is
// the blossom of the piece holding its Greville site; rounding grows with how far the knots of
// its support lie outside that piece, relative to the piece's length.
Eigen::MatrixXd coefficients_in_space(const PiecewiseBezier& spline, int degree,
                                      const std::vector<double>& knots);

// The same spline with the breaks `breaks` (which must contain its own, same ends).
PiecewiseBezier refined(const PiecewiseBezier& spline, const std::vector<double>& breaks);
// The sorted union of the breaks of a and b (which must span the same domain).
std::vector<double> merged_breaks(const PiecewiseBezier& a, const PiecewiseBezier& b);

// The same spline of degree `degree` >= spline.degree.
PiecewiseBezier elevated(const PiecewiseBezier& spline, int degree);

// f g for a scalar f (one column). Any breaks (merged).
PiecewiseBezier product(const PiecewiseBezier& f, const PiecewiseBezier& g);

template <int Dim>
PiecewiseBezier to_piecewise_bezier(const BSplineCurve<Dim>& curve) {
  return to_piecewise_bezier(to_coefficient_spline(curve));
}

}  // namespace meshspline::spline
