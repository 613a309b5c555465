#pragma once
// Validity of a B-spline knot vector for a given degree and number of basis functions.
#include <cstddef>
#include <span>
#include <string_view>

namespace meshspline::spline {

// Throws InputError, naming `what` (e.g. "B-spline curve", "B-spline surface, u direction")
// and the offending index, unless 0 <= degree <= kMaxDegree, count >= degree + 1,
// knots.size() == count + degree + 1, every knot is finite, knots are non-decreasing, no knot
// is repeated more than degree + 1 times, and the domain [knots[degree], knots[count]] is
// non-empty.
void validate_knot_vector(std::span<const double> knots, int degree, std::size_t count,
                          std::string_view what);

}  // namespace meshspline::spline
