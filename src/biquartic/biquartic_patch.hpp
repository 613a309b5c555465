#pragma once
// One G1 biquartic patch from its four boundary curves and normals (seed 001 Sec. 3.2):
//   X = sum_{i,j} c_ij f_i(u) f_j(v)      (f: shape_functions.hpp, 25 vector coefficients)
// Vertex part (bicubic Hermite, Tables 1-3): corner points, the 8 curve end tangents and 4
// unknown twists c_22, c_32, c_23, c_33. Mid-edge part (Table 4): the value terms c_40, c_41,
// c_04, c_14 vanish (the edges are cubic, reproduced by the Hermite part); the four slope
// terms c_42, c_43, c_24, c_34 add B(t) e to the cross-boundary derivative of their edge.
// Middle node: c_44 B(u) B(v), no effect on values or derivatives along the boundary.
// G1 (2.5): along each side N . (cross-boundary derivative) = 0, a degree-7 polynomial
// vanishing at the ends (3.53), imposed at 6 interior points: 24 linear conditions on the
// 27 unknowns. They are dependent (each corner's n . twist appears in two sides); the
// solution is the one of least thin-plate energy int |D_uu|^2 + 2|D_uv|^2 + |D_vv|^2 of the
// change D = X - C from the bilinearly blended Coons patch C of the four sides (3.54-3.56 take
// X itself; docs/biquartic.md), applied to the whole null space, so it also fixes the bubble,
// by SVD.
#include <Eigen/Core>

#include "biquartic/cubic_normal.hpp"
#include "biquartic/hermite_curve.hpp"
#include "spline/bezier_surface.hpp"

namespace meshspline::biquartic {

struct BoundaryCurve {
  HermiteCurve curve;
  CubicNormal normal;
};

// Each side runs in its increasing parameter: south X(u, 0), east X(1, v), north X(u, 1),
// west X(0, v). Corners must agree (south.p0 = west.p0 etc.).
struct PatchBoundaryCurves {
  BoundaryCurve south, east, north, west;
};

struct BiquarticPatch {
  spline::BezierSurface surface;  // degree (4, 4) on [0, 1]^2
  int rank = 0;                   // of the 24 G1 conditions
  double g1_residual = 0;         // largest |N . CBD| / (|N| L) at the conditions' points
};

enum class PatchKind {
  kBiquartic,  // Sec. 3.2: twists, mid-edge slope terms and middle node unknown
  kBicubic,    // Sec. 4.2: twists only (3 conditions per side suffice for the degree-4
               // N . CBD with linear normals; the 6 points make a least-squares fit where
               // the twists cannot meet them)
};

// The patch of the given kind, as a (4, 4) Bezier surface (a bicubic one is exact at degree 4).
BiquarticPatch hermite_patch(const PatchBoundaryCurves& sides, PatchKind kind);

// The 25 coefficients c_ij (index 5 i + j) as the (4, 4) Bezier surface.
spline::BezierSurface bezier_from_coefficients(const std::array<Eigen::Vector3d, 25>& c);

}  // namespace meshspline::biquartic
