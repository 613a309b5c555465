#pragma once
// Local differential geometry of a parametric surface S(u, v) at one point, from its first
// and second partial derivatives (do Carmo, Differential Geometry of Curves and Surfaces,
// sections 3-2 and 3-3). The functions take the partials, not a spline, so that the formulas
// can be checked on analytic surfaces apart from spline evaluation.
//
// Sign convention: the normal is N = S_u x S_v / |S_u x S_v| and II = [S_uu.N S_uv.N;
// S_uv.N S_vv.N], so a normal curvature is positive where the surface bends towards N.
#include <Eigen/Core>
#include <optional>

#include "meshspline/bspline_surface.hpp"
#include "meshspline/knot_side.hpp"
#include "meshspline/surface_jet.hpp"

namespace meshspline {

struct FundamentalForms {
  Eigen::Matrix2d first;   // I = [E F; F G]
  Eigen::Matrix2d second;  // II = [L M; M N] with respect to the unit normal
};

// k1 >= k2, with unit principal directions d1, d2 in R^3 (tangent to the surface).
struct PrincipalCurvatures {
  double k1 = 0;
  double k2 = 0;
  Eigen::Vector3d d1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d d2 = Eigen::Vector3d::Zero();
};

// The jet of a spline patch at (u, v), each derivative taken from the given side of a knot.
SurfaceJet surface_jet(const BSplineSurface& surface, double u, double v,
                       KnotSide side_u = KnotSide::kRight, KnotSide side_v = KnotSide::kRight);

// Empty at a singular point.
std::optional<FundamentalForms> fundamental_forms(const SurfaceJet& jet);

// Weingarten map W = I^-1 II in parameter coordinates: -dN(a S_u + b S_v) = [S_u S_v] W (a, b).
Eigen::Matrix2d shape_operator(const FundamentalForms& forms);

// The shape operator as a symmetric 2x2 matrix in the orthonormal basis (e1, e2) of a plane
// close to the tangent plane (as when comparing two patches that meet at a small angle).
// A vector e1 c1 + e2 c2 is mapped to the tangent vector of least-squares parameter
// coordinates, so on the exact tangent plane the result is S with c.S c = normal curvature
// in the direction c. normal_sign = -1 uses -N (and -II). Empty at a singular point.
std::optional<Eigen::Matrix2d> shape_operator_in_basis(const SurfaceJet& jet,
                                                       const Eigen::Vector3d& e1,
                                                       const Eigen::Vector3d& e2,
                                                       double normal_sign = 1.0);

double gaussian_curvature(const FundamentalForms& forms);  // det II / det I
double mean_curvature(const FundamentalForms& forms);      // trace(W) / 2

// Empty at a singular point.
std::optional<PrincipalCurvatures> principal_curvatures(const SurfaceJet& jet);

}  // namespace meshspline
