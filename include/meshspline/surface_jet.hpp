#pragma once
// Position and partials up to second order of a parametric surface S(u, v) at one point, and
// whether S_u and S_v span a plane there (do Carmo, Differential Geometry of Curves and Surfaces,
// section 2-4). Every surface of the project gives its jets in this form: the spline patches
// (differential_geometry.hpp) and the Catmull-Clark limit surface (catmull_clark_limit.hpp).
#include <Eigen/Geometry>
#include <optional>

namespace meshspline {

struct SurfaceJet {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d su = Eigen::Vector3d::Zero();
  Eigen::Vector3d sv = Eigen::Vector3d::Zero();
  Eigen::Vector3d suu = Eigen::Vector3d::Zero();
  Eigen::Vector3d suv = Eigen::Vector3d::Zero();
  Eigen::Vector3d svv = Eigen::Vector3d::Zero();
};

// Relative size of |S_u x S_v| against |S_u|^2 + |S_v|^2 below which the parametrization is
// treated as singular (a collapsed side, a cusp): there the normal and curvature are undefined.
inline constexpr double kSingularParametrization = 1e-10;

// True where S_u and S_v span a plane (see kSingularParametrization).
inline bool is_regular(const SurfaceJet& jet) {
  return jet.su.cross(jet.sv).norm() >
         kSingularParametrization * (jet.su.squaredNorm() + jet.sv.squaredNorm());
}

// Unit normal S_u x S_v / |S_u x S_v|; empty at a singular point.
inline std::optional<Eigen::Vector3d> unit_normal(const SurfaceJet& jet) {
  if (!is_regular(jet)) return std::nullopt;
  return jet.su.cross(jet.sv).normalized();
}

}  // namespace meshspline
