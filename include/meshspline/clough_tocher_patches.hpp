#pragma once
// Clough-Tocher results as a PatchSet: every cubic piece is exactly a bicubic Bezier patch
// with one collapsed side. With (s, t) -> barycentric (1 - s, s (1 - t), s t) on the piece
// (A, B, C), B^3_ijk = B^3_{j+k}(s) B^{j+k}_k(t); elevating the t factor to degree 3 gives
// the 16 control points in closed form. u = s, v = t; the west side u = 0 is the corner A
// (the split point P4), the east side u = 1 is the macro edge (B, C).
#include <string>

#include "meshspline/bspline_surface.hpp"
#include "meshspline/clough_tocher_interpolant.hpp"
#include "meshspline/patch_set.hpp"

namespace meshspline::clough_tocher {

// PatchSet::method starts with one of these; the rest says how the data were obtained.
inline constexpr const char* kHeightFieldMethodPrefix = "ct-height";
inline constexpr const char* kSurfaceMethodPrefix = "ct-surface";

BSplineSurface collapsed_bicubic(const CubicNet<Eigen::Vector3d>& net);

// The inverse: throws InputError unless s is a single bicubic Bezier patch on [0, 1]^2 whose
// control points are those of a cubic triangle (to 1e-9 relative).
CubicNet<Eigen::Vector3d> cubic_triangle_of(const BSplineSurface& s);

// Three patches per triangle (piece k of triangle t is patch 3 t + k, Patch::face = t),
// with corner vertices, macro edges (numbered in sorted (min, max) order) and adjacency.
// The height field's patches are its graph (x, y, f(x, y)); its sites must have z = 0.
PatchSet height_field_patches(const ScalarInterpolant& field, const std::string& method);
PatchSet surface_patches(const SurfaceInterpolant& surface, const std::string& method);

}  // namespace meshspline::clough_tocher
