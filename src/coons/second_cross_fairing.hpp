#pragma once
// The free tangential parts of the second cross-boundary derivatives, chosen for a fair patch.
//
// Sec. 6.6 asks, at each patch corner, for one tangential vector equation in four scalars: the
// second derivatives at that end of gamma and delta (W = ... + gamma I' + delta T, Eq. 14) on
// the two sides that meet there (c'', d'' of the side leaving the corner, a'', b'' of the side
// arriving). Two of the four are free, and they belong to this patch alone: the other face of
// an edge has its own gamma and delta, and G2 across the edge holds whatever they are. The
// paper takes the least change of proposals; on long thin quads that pinches the patch inside
// (catmark_lefthanded: 91 % of the thin-plate energy in 12 of 434 patches). Here the eight free
// scalars of a patch minimize its thin-plate energy, integral of |S_xx|^2 + 2 |S_xy|^2 + |S_yy|^2
// over the surface, with the metric frozen at the least-change patch (so the energy is
// quadratic); the result is kept where the energy with its own metric is lower.
#include <array>

#include "coons/edge_end_conditions.hpp"
#include "coons/g2_patch.hpp"
#include "meshspline/bspline_surface.hpp"

namespace meshspline::coons {

// The end conditions of one face: tails[k] and heads[k] at the tail and the head of its k-th
// halfedge (counter-clockwise), as g2_left_side takes them.
struct FaceEnds {
  std::array<EdgeEnd, 4> tails;
  std::array<EdgeEnd, 4> heads;
};

// The G2 patch of the face's sides as the ends give them.
G2Patch g2_face_patch(const FaceEnds& ends);

// Thin-plate energy of a patch of the G2 spline space (g2_patch.hpp) by Gauss-Legendre
// quadrature (10 nodes per knot span), with the first fundamental form of `metric` (a patch of
// the same space) in place of its own.
double frozen_thin_plate_energy(const BSplineSurface& patch, const BSplineSurface& metric);

// The face's ends with their free Sec. 6.6 tangential unknowns at the fairest (see above), or
// as they were where that is not fairer; the corner conditions hold as they did.
FaceEnds fairest_face_ends(FaceEnds ends);

}  // namespace meshspline::coons
