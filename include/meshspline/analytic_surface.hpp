#pragma once
// Surfaces with a closed-form point-to-surface distance, to measure how well a result
// approximates the shape a test mesh was sampled from.
#include <Eigen/Core>
#include <variant>

namespace meshspline {

struct Sphere {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 1;
};

// Ring torus: the circle of radius major_radius around axis through center, swept by a
// circle of radius minor_radius (major_radius > minor_radius > 0).
struct Torus {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double major_radius = 2;
  double minor_radius = 1;
};

// Infinite circular cylinder around the line through point along axis.
struct Cylinder {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double radius = 1;
};

struct Plane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

using AnalyticSurface = std::variant<Sphere, Torus, Cylinder, Plane>;

// Throws InputError for non-finite data, a radius <= 0, a torus that is not a ring torus, or a
// zero axis / normal.
void validate(const AnalyticSurface& surface);

// Unsigned Euclidean distance from p to the surface (axes and normals need not be unit).
double distance_to(const AnalyticSurface& surface, const Eigen::Vector3d& p);

}  // namespace meshspline
