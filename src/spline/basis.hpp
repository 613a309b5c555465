#pragma once
// B-spline basis functions N_{i,p} and their derivatives (Piegl & Tiller, The NURBS Book,
// algorithms A2.1-A2.3), computed into fixed-size buffers so that evaluation never allocates.
// Preconditions: the knot vector passed validate_knot_vector (spline/knot_vector.hpp).
#include <array>
#include <span>

#include "meshspline/knot_side.hpp"

namespace meshspline::spline {

// Highest degree supported per direction (seed 000 needs up to 11).
inline constexpr int kMaxDegree = 15;

// values[j] = N_{span-p+j, p}(t) for j = 0..p.
using BasisValues = std::array<double, kMaxDegree + 1>;
// ders[k][j] = d^k N_{span-p+j, p} / dt^k (t) for k = 0..min(order, p), j = 0..p.
// Rows k > min(order, p) are not written (those derivatives are zero).
using BasisDerivatives = std::array<BasisValues, kMaxDegree + 1>;

// Index i of the non-empty knot span holding t, degree <= i < count (count = number of
// basis functions = knots.size() - degree - 1):
//   kRight: knots[i] <= t < knots[i+1];   kLeft: knots[i] < t <= knots[i+1].
// At or beyond the domain ends the first or last span is returned, so t = domain end works
// with kRight and t = domain start with kLeft; outside the domain the end spans' polynomials
// are extended.
int find_span(std::span<const double> knots, int degree, double t,
              KnotSide side = KnotSide::kRight);

BasisValues basis_functions(std::span<const double> knots, int degree, int span, double t);

BasisDerivatives basis_function_derivatives(std::span<const double> knots, int degree, int span,
                                            double t, int order);

}  // namespace meshspline::spline
