#pragma once
// Evaluating a patch at the points the continuity measures compare: along its sides, at its
// corners and on either side of a knot line, each from inside its own domain.
#include <Eigen/Core>
#include <optional>

#include "meshspline/continuity.hpp"
#include "meshspline/differential_geometry.hpp"
#include "meshspline/patch_set.hpp"

namespace meshspline::analysis {

struct SurfaceSample {
  SurfaceJet jet;
  // Unit normal S_u x S_v; at a singular point on a collapsed side's end, its limit from
  // inside the domain; empty where neither exists.
  std::optional<Eigen::Vector3d> normal;
  Eigen::Vector3d tangent = Eigen::Vector3d::Zero();  // along the curve sampled
};

// Evaluates at (u, v) taking the knot span inside the domain at the domain's edges and
// side_u / side_v elsewhere.
SurfaceJet domain_jet(const BSplineSurface& surface, double u, double v,
                      KnotSide side_u = KnotSide::kRight, KnotSide side_v = KnotSide::kRight);

// Parameter (u, v) at t in [0, 1] along side, in the side's counter-clockwise direction (the
// side's end exactly at t = 1).
Eigen::Vector2d side_parameter(const BSplineSurface& surface, PatchSide side, double t);

// Parameter (u, v) of sample i of n (both ends included, hit exactly) along side, in the
// side's counter-clockwise direction.
Eigen::Vector2d side_parameter(const BSplineSurface& surface, PatchSide side, int i, int n);

// Sample i of n along side (see side_parameter), with the side's tangent.
SurfaceSample side_sample(const BSplineSurface& surface, PatchSide side, int i, int n);

// Corner k (0..3) of the patch, see PatchSide.
SurfaceSample corner_sample(const BSplineSurface& surface, int corner);

// Sample i of n along the knot line direction (0: u = knot, 1: v = knot), on the span to the
// left or right of the knot.
SurfaceSample knot_line_sample(const BSplineSurface& surface, int direction, double knot, int i,
                               int n, KnotSide side);

// The four measures between two samples of surfaces meeting there. sign_b = -1 flips b's
// normal. A measure that is undefined at either sample is left empty.
struct SampleJumps {
  double g0 = 0;
  std::optional<double> g1;
  std::optional<double> g2_abs;
  std::optional<double> g2_rel;
};
SampleJumps measure_jumps(const SurfaceSample& a, const SurfaceSample& b, double sign_b,
                          double diagonal);

// Angle between two vectors in [0, pi], accurate near 0 and pi.
double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

// An orthonormal basis (e1, e2) of the plane normal to the unit vector `normal`, with e1
// along `direction` projected into the plane (any direction when that projection vanishes).
struct TangentBasis {
  Eigen::Vector3d e1;
  Eigen::Vector3d e2;
};
TangentBasis tangent_basis(const Eigen::Vector3d& normal, const Eigen::Vector3d& direction);

// Spectral norm of a symmetric 2x2 matrix: its largest absolute eigenvalue.
double spectral_norm(const Eigen::Matrix2d& symmetric);

}  // namespace meshspline::analysis
