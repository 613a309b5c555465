#pragma once
// Single IDW patches for the biquartic layer's IDW tests.
#include <Eigen/Core>
#include <array>

#include "biquartic/idw_patch.hpp"

namespace meshspline::biquartic::test {

inline IdwEdge edge(const Eigen::Vector3d& p0, const Eigen::Vector3d& n0, const Eigen::Vector3d& p1,
                    const Eigen::Vector3d& n1) {
  return {edge_curve(p0, n0.normalized(), p1, n1.normalized()), n0.normalized(), n1.normalized()};
}

// Corners p[k] with normals n[k], counter-clockwise.
inline IdwSides sides(const std::array<Eigen::Vector3d, 4>& p,
                      const std::array<Eigen::Vector3d, 4>& n) {
  return {edge(p[0], n[0], p[1], n[1]), edge(p[1], n[1], p[2], n[2]), edge(p[3], n[3], p[2], n[2]),
          edge(p[0], n[0], p[3], n[3])};
}

// A cube face projected to the unit sphere, normals radial.
inline IdwSides spherical_quad() {
  std::array<Eigen::Vector3d, 4> p = {Eigen::Vector3d(-1, -1, 1), Eigen::Vector3d(1, -1, 1),
                                      Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(-1, 1, 1)};
  for (auto& x : p) x.normalize();
  return sides(p, p);
}

// A skew quad with tilted normals and unequal sides.
inline IdwSides skew_quad() {
  return sides({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2, 0.3, 0.2),
                Eigen::Vector3d(1.7, 1.4, 0.5), Eigen::Vector3d(-0.2, 0.9, -0.1)},
               {Eigen::Vector3d(0.1, -0.2, 1), Eigen::Vector3d(-0.3, 0.1, 1),
                Eigen::Vector3d(0.2, 0.4, 1), Eigen::Vector3d(-0.1, 0.3, 1)});
}

}  // namespace meshspline::biquartic::test
