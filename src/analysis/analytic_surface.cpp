#include "meshspline/analytic_surface.hpp"

#include <cmath>

#include "meshspline/error.hpp"

namespace meshspline {
namespace {

bool finite(const Eigen::Vector3d& v) {
  return v.allFinite();
}

void require(bool condition, const char* message) {
  if (!condition) throw InputError(message);
}

struct Validator {
  void operator()(const Sphere& s) const {
    require(finite(s.center) && std::isfinite(s.radius) && s.radius > 0,
            "sphere needs a finite center and a radius > 0");
  }
  void operator()(const Torus& t) const {
    require(finite(t.center) && finite(t.axis) && t.axis.norm() > 0,
            "torus needs a finite center and a non-zero finite axis");
    require(std::isfinite(t.major_radius) && t.minor_radius > 0 && t.major_radius > t.minor_radius,
            "torus needs radii R > r > 0 (a ring torus)");
  }
  void operator()(const Cylinder& c) const {
    require(finite(c.point) && finite(c.axis) && c.axis.norm() > 0,
            "cylinder needs a finite point and a non-zero finite axis");
    require(std::isfinite(c.radius) && c.radius > 0, "cylinder needs a radius > 0");
  }
  void operator()(const Plane& p) const {
    require(finite(p.point) && finite(p.normal) && p.normal.norm() > 0,
            "plane needs a finite point and a non-zero finite normal");
  }
};

struct Distance {
  const Eigen::Vector3d& p;
  double operator()(const Sphere& s) const { return std::abs((p - s.center).norm() - s.radius); }
  double operator()(const Torus& t) const {
    // Distance to the core circle, minus the tube radius.
    const Eigen::Vector3d q = p - t.center;
    const Eigen::Vector3d axis = t.axis.normalized();
    const double height = q.dot(axis);
    const double rho = (q - height * axis).norm();
    return std::abs(std::hypot(rho - t.major_radius, height) - t.minor_radius);
  }
  double operator()(const Cylinder& c) const {
    const Eigen::Vector3d q = p - c.point;
    const Eigen::Vector3d axis = c.axis.normalized();
    return std::abs((q - q.dot(axis) * axis).norm() - c.radius);
  }
  double operator()(const Plane& plane) const {
    return std::abs((p - plane.point).dot(plane.normal.normalized()));
  }
};

}  // namespace

void validate(const AnalyticSurface& surface) {
  std::visit(Validator{}, surface);
}

double distance_to(const AnalyticSurface& surface, const Eigen::Vector3d& p) {
  return std::visit(Distance{p}, surface);
}

}  // namespace meshspline
