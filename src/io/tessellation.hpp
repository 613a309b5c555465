#pragma once
// Triangle meshes sampled from a PatchSet for viewers and FE pre-processors: exact positions,
// normals and curvatures from the patches' analytic derivatives, vertices welded along shared
// boundaries so that a closed result gives a closed (watertight) mesh.
#include <Eigen/Core>
#include <array>
#include <functional>
#include <vector>

#include "meshspline/differential_geometry.hpp"
#include "meshspline/patch_set.hpp"

namespace meshspline::io {

struct TessellationOptions {
  // Either samples >= 2 (a samples x samples grid of vertices per patch) or, when samples is
  // 0, a chord tolerance > 0 (relative to nothing: a length, in model units).
  int samples = 0;
  double chord_tolerance = 0;
};

struct VertexCurvature {
  double k1 = 0;  // principal curvatures, k1 >= k2, signed towards the normal
  double k2 = 0;
  double mean = 0;
  double gauss = 0;
};

struct Tessellation {
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector3d> normals;  // unit S_u x S_v
  std::vector<VertexCurvature> curvatures;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from the normal
};

// Vertices closer than this fraction of the bounding-box diagonal are merged (only vertices
// on patch boundaries are candidates).
inline constexpr double kWeldTolerance = 1e-7;
// Upper limit of segments per patch direction for the adaptive rule.
inline constexpr int kMaxSegments = 1024;

// Segments per patch in u and v. With a chord tolerance T, a direction of parameter length L
// gets n segments with (L/n)^2 M / 8 <= T / 3 for M the bound on |S_uu| (resp. |S_vv|) from
// the control net of the second derivative, then both grow until
// 2 h_u h_v M_uv / 8 <= T / 3: the chord error of the bilinear cell, (h_u^2 M_uu +
// 2 h_u h_v M_uv + h_v^2 M_vv) / 8, stays below T. Sides that meet get the larger count.
std::vector<std::array<int, 2>> segment_counts(const PatchSet& patch_set,
                                               const TessellationOptions& options);

// The exact surface of patch `patch` at (u, v) in its B-spline's domain, for methods whose
// B-splines only approximate it (--method idw): position and partials (second partials zero
// where unknown; then the curvatures are zero).
using PatchEvaluator = std::function<SurfaceJet(std::size_t patch, double u, double v)>;

// Throws InputError for invalid options. With `exact`, vertices, normals and curvatures come
// from it instead of the B-splines (which still give the segment counts).
Tessellation tessellate(const PatchSet& patch_set, const TessellationOptions& options,
                        const PatchEvaluator& exact = {});

}  // namespace meshspline::io
