#pragma once
// Lower-degree approximations of patches for CAD systems that take them more readily (as
// commercial SubD-to-NURBS converters offer): each patch fitted by a B-spline of degree
// (3, 3) on uniform knots by least squares, its sides first, so that patches that share a side
// share its fit and meet without a gap (up to rounding); their G1 and G2 hold only to the fit's
// accuracy, which the checker measures on the result.
#include "meshspline/bspline_surface.hpp"
#include "meshspline/patch_set.hpp"

namespace meshspline::spline {

inline constexpr int kApproximationDegree = 3;

// The approximation of s with `spans` uniform spans per direction over s's domain (1..64): the
// four corners interpolated, each side the least-squares fit of samples along it, the inner
// control points the least-squares fit of a grid of samples with the sides held. Throws
// InputError for spans out of range.
BSplineSurface approximate_surface(const BSplineSurface& s, int spans);

struct PatchApproximation {
  PatchSet patches;
  double largest_distance = 0;  // over every patch, |approximation(u, v) - patch(u, v)| on a
                                // 33 x 33 grid of each domain: an upper bound of the gap
};

// Every patch approximated (on all oneTBB threads; the same bits on any count).
PatchApproximation approximate_patches(const PatchSet& patches, int spans);

}  // namespace meshspline::spline
