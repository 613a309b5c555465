#include "biquartic/patch_fold.hpp"

#include <Eigen/Geometry>

namespace meshspline::biquartic {
namespace {

Eigen::Vector3d unit_normal(const BoundaryCurve& side, double t) {
  return side.normal.value(t).normalized();
}

// The Coons interpolant of the side normals (sides run as in PatchBoundaryCurves); on a side
// it is that side's normal.
Eigen::Vector3d expected_normal(const PatchBoundaryCurves& s, double u, double v) {
  const Eigen::Vector3d c00 = s.south.normal.n0, c10 = s.south.normal.n1;
  const Eigen::Vector3d c01 = s.north.normal.n0, c11 = s.north.normal.n1;
  const Eigen::Vector3d ruled = (1 - v) * unit_normal(s.south, u) + v * unit_normal(s.north, u) +
                                (1 - u) * unit_normal(s.west, v) + u * unit_normal(s.east, v);
  const Eigen::Vector3d bilinear =
      (1 - u) * (1 - v) * c00 + u * (1 - v) * c10 + (1 - u) * v * c01 + u * v * c11;
  return ruled - bilinear;
}

}  // namespace

std::optional<PatchFold> find_fold(const spline::BezierSurface& surface,
                                   const PatchBoundaryCurves& sides, int n) {
  std::optional<PatchFold> worst;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
      const SurfacePartials d = surface.derivatives(u, v, 1, 1);
      const Eigen::Vector3d normal = d(1, 0).cross(d(0, 1));
      const Eigen::Vector3d expected = expected_normal(sides, u, v);
      const double length = normal.norm() * expected.norm();
      const double cosine = length > 0 ? normal.dot(expected) / length : 0.0;
      if (cosine <= 0 && (!worst || cosine < worst->cosine)) worst = PatchFold{u, v, cosine};
    }
  return worst;
}

}  // namespace meshspline::biquartic
