#pragma once
// The inner control points of a patch, the ones no boundary condition fixes, chosen for a fair
// patch (docs/coons.md, "Where we depart": faired interiors).
//
// Along each side of a clamped B-spline patch the position and the cross-boundary derivatives
// of orders below `band` depend on the `band` rows of control points nearest that side alone.
// A Coons Boolean sum (Shi et al. Sec. 6.7) fills the points inside those bands by blending the
// sides, and where the sides' twists disagree the blend bulges in the middle of the patch. Those
// inner points touch no neighbour, no corner and no continuity condition, so they are free.
// Here they minimize the thin-plate energy in a parameter plane scaled to the patch,
//   integral of |S_xx|^2 + 2 |S_xy|^2 + |S_yy|^2 dx dy,  (x, y) = (alpha u, beta v),
// alpha and beta the mean lengths of the sides along u and along v (their ratio rounded to a
// power of 2^(1/2) within [1/8, 8]): a linear map of the outer bands, made once per spline
// space and ratio. That energy measures the parametrization too, so a caller keeps the faired
// patch where its bending energy (spline/bending_energy.hpp) is lower.
#include "meshspline/bspline_surface.hpp"

namespace meshspline::spline {

// The patch with its inner control points at the fairest for its outer bands (as it was when no
// point is free: 2 band rows or fewer in a direction).
BSplineSurface faired_interior(BSplineSurface patch, int band);

}  // namespace meshspline::spline
