#include "analysis/surface_sample.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "spline/parameter_samples.hpp"

namespace meshspline::analysis {
namespace {

// +1 / -1 where u (or v) is on the domain's start / end edge, so that the domain lies
// towards increasing / decreasing parameter; 0 inside.
double inward(double x, double start, double end) {
  if (x == start) return 1.0;
  if (x == end) return -1.0;
  return 0.0;
}

// On a collapsed side one partial vanishes along the side, e.g. S_u(u, v0) = 0; then
// S_u(u, v0 + e) = e S_uv + O(e^2) and the normal's limit from inside is along S_uv x S_v.
std::optional<Eigen::Vector3d> limit_normal(const SurfaceJet& jet, double inward_u,
                                            double inward_v) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  double scale = 0;
  if (jet.su.squaredNorm() <= jet.sv.squaredNorm()) {
    n = inward_v * jet.suv.cross(jet.sv);
    scale = jet.suv.squaredNorm() + jet.sv.squaredNorm();
  } else {
    n = inward_u * jet.su.cross(jet.suv);
    scale = jet.su.squaredNorm() + jet.suv.squaredNorm();
  }
  if (!(n.norm() > kSingularParametrization * scale)) return std::nullopt;
  return n.normalized();
}

SurfaceSample make_sample(const BSplineSurface& surface, double u, double v, KnotSide side_u,
                          KnotSide side_v) {
  SurfaceSample sample;
  sample.jet = domain_jet(surface, u, v, side_u, side_v);
  sample.normal = unit_normal(sample.jet);
  if (!sample.normal) {
    sample.normal = limit_normal(sample.jet, inward(u, surface.u_start(), surface.u_end()),
                                 inward(v, surface.v_start(), surface.v_end()));
  }
  return sample;
}

}  // namespace

SurfaceJet domain_jet(const BSplineSurface& surface, double u, double v, KnotSide side_u,
                      KnotSide side_v) {
  if (u == surface.u_start()) side_u = KnotSide::kRight;
  if (u == surface.u_end()) side_u = KnotSide::kLeft;
  if (v == surface.v_start()) side_v = KnotSide::kRight;
  if (v == surface.v_end()) side_v = KnotSide::kLeft;
  return surface_jet(surface, u, v, side_u, side_v);
}

Eigen::Vector2d side_parameter(const BSplineSurface& surface, PatchSide side, double t) {
  const double u0 = surface.u_start();
  const double u1 = surface.u_end();
  const double v0 = surface.v_start();
  const double v1 = surface.v_end();
  switch (side) {
    case PatchSide::kSouth:
      return {spline::along(t, u0, u1), v0};
    case PatchSide::kEast:
      return {u1, spline::along(t, v0, v1)};
    case PatchSide::kNorth:
      return {spline::along(t, u1, u0), v1};
    case PatchSide::kWest:
      return {u0, spline::along(t, v1, v0)};
  }
  return {u0, v0};
}

Eigen::Vector2d side_parameter(const BSplineSurface& surface, PatchSide side, int i, int n) {
  return side_parameter(surface, side, i == n - 1 ? 1.0 : static_cast<double>(i) / (n - 1));
}

SurfaceSample side_sample(const BSplineSurface& surface, PatchSide side, int i, int n) {
  const Eigen::Vector2d uv = side_parameter(surface, side, i, n);
  SurfaceSample sample = make_sample(surface, uv.x(), uv.y(), KnotSide::kRight, KnotSide::kRight);
  switch (side) {
    case PatchSide::kSouth:
      sample.tangent = sample.jet.su;
      break;
    case PatchSide::kEast:
      sample.tangent = sample.jet.sv;
      break;
    case PatchSide::kNorth:
      sample.tangent = -sample.jet.su;
      break;
    case PatchSide::kWest:
      sample.tangent = -sample.jet.sv;
      break;
  }
  return sample;
}

SurfaceSample corner_sample(const BSplineSurface& surface, int corner) {
  return side_sample(surface, static_cast<PatchSide>(corner), 0, 2);
}

SurfaceSample knot_line_sample(const BSplineSurface& surface, int direction, double knot, int i,
                               int n, KnotSide side) {
  SurfaceSample sample;
  if (direction == 0) {
    sample = make_sample(surface, knot,
                         spline::sample_parameter(i, n, surface.v_start(), surface.v_end()), side,
                         KnotSide::kRight);
    sample.tangent = sample.jet.sv;
  } else {
    sample =
        make_sample(surface, spline::sample_parameter(i, n, surface.u_start(), surface.u_end()),
                    knot, KnotSide::kRight, side);
    sample.tangent = sample.jet.su;
  }
  return sample;
}

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

TangentBasis tangent_basis(const Eigen::Vector3d& normal, const Eigen::Vector3d& direction) {
  Eigen::Vector3d e1 = direction - direction.dot(normal) * normal;
  if (!(e1.norm() > 1e-12 * direction.norm())) {
    int axis = 0;
    normal.cwiseAbs().minCoeff(&axis);
    e1 = normal.cross(Eigen::Vector3d::Unit(axis));
  }
  e1.normalize();
  return {e1, normal.cross(e1)};
}

double spectral_norm(const Eigen::Matrix2d& s) {
  const double mean = 0.5 * (s(0, 0) + s(1, 1));
  const double radius = std::hypot(0.5 * (s(0, 0) - s(1, 1)), s(0, 1));
  return std::abs(mean) + radius;
}

SampleJumps measure_jumps(const SurfaceSample& a, const SurfaceSample& b, double sign_b,
                          double diagonal) {
  SampleJumps jumps;
  jumps.g0 = (a.jet.point - b.jet.point).norm() / diagonal;
  if (!a.normal || !b.normal) return jumps;
  const Eigen::Vector3d normal_b = sign_b * *b.normal;
  jumps.g1 = angle_between(*a.normal, normal_b);
  if (!is_regular(a.jet) || !is_regular(b.jet)) return jumps;
  // measuring-smoothness.md: the common basis comes from the averaged normal and the
  // boundary tangent.
  const Eigen::Vector3d sum = *a.normal + normal_b;
  const Eigen::Vector3d normal = sum.norm() > 1e-8 ? sum.normalized() : *a.normal;
  const TangentBasis basis = tangent_basis(normal, a.tangent);
  const Eigen::Matrix2d shape_a = *shape_operator_in_basis(a.jet, basis.e1, basis.e2, 1.0);
  const Eigen::Matrix2d shape_b = *shape_operator_in_basis(b.jet, basis.e1, basis.e2, sign_b);
  jumps.g2_abs = spectral_norm(shape_a - shape_b);
  const double curvature =
      std::max({spectral_norm(shape_a), spectral_norm(shape_b), 1.0 / diagonal});
  jumps.g2_rel = *jumps.g2_abs / curvature;
  return jumps;
}

}  // namespace meshspline::analysis
