#pragma once
// Whether a patch folds: G1 (N . CBD = 0 along each side) fixes the patch normal only up to
// sign, and nothing in the construction keeps S_u x S_v from turning over inside the patch
// or along a side. The check compares the patch normal at a grid of points with the normal the
// curve net asks for there: along a side the edge's cubic normal N(t) (what G1 makes the patch
// normal equal to), inside the bilinearly blended Coons interpolant of the four sides'
// normals. A patch folds where the two point to opposite sides (cosine <= 0) or S_u x S_v
// vanishes.
#include <optional>

#include "biquartic/biquartic_patch.hpp"
#include "spline/bezier_surface.hpp"

namespace meshspline::biquartic {

struct PatchFold {
  double u = 0, v = 0;  // the grid point of the smallest cosine
  double cosine = 0;    // of the angle between S_u x S_v and the expected normal there
};

// The worst grid point of an (n + 1) x (n + 1) grid on [0, 1]^2 when the patch folds there.
std::optional<PatchFold> find_fold(const spline::BezierSurface& surface,
                                   const PatchBoundaryCurves& sides, int n = 16);

}  // namespace meshspline::biquartic
