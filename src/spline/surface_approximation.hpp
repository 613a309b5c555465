#pragma once
// Lower-degree approximations of patches for CAD systems that take them more readily (as
// commercial SubD-to-NURBS converters offer): each patch fitted by a B-spline of degree
// (3, 3) on uniform knots by least squares, its sides first, so that patches that share a side
// share its fit and meet without a gap (up to rounding); their G1 holds at the corners and
// along the sides only to the fit's accuracy, G2 not at all, as the checker measures.
#include "meshspline/bspline_surface.hpp"
#include "meshspline/patch_set.hpp"

namespace meshspline::spline {

inline constexpr int kApproximationDegree = 3;

// The approximation of s with `spans` uniform spans per direction over s's domain (1..16): the
// corners and their first derivatives along the sides interpolated; the rest of each side the
// least-squares fit of samples along it; the second ring of control points the least-squares
// fit of the cross-boundary derivatives along the four sides; the points inside it the
// least-squares fit of a grid of samples. Throws InputError for spans out of range.
BSplineSurface approximate_surface(const BSplineSurface& s, int spans);

struct PatchApproximation {
  PatchSet patches;
  // The largest |approximation(u, v) - patch(u, v)| found on a 33 x 33 grid of each domain: at
  // those points at least the distance between the two surfaces, and at most the largest such
  // value over the whole domain.
  double largest_distance = 0;
};

// Every patch approximated (on all oneTBB threads; the same bits on any count).
PatchApproximation approximate_patches(const PatchSet& patches, int spans);

}  // namespace meshspline::spline
