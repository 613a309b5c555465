#pragma once
// Irregular vertex stars of any valence sampled from the unit sphere: neighbours at geodesic
// distance h * rho_i in directions theta_i (fixed jitter, so no symmetry makes an estimate exact).
// The unit sphere with outward normal has second fundamental form -I: the true normal components
// of the structural derivatives are C^_ii = -|V_i|^2 and C^_ij = -V_i . V_j.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <vector>

#include "coons/vertex_jets.hpp"
#include "coons/vertex_star.hpp"

namespace meshspline::coons::testing {

struct SphereStar {
  int valence = 5;
  double h = 0.1;
  Eigen::Vector3d centre_point = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();

  Eigen::Vector3d e1() const {
    return (Eigen::Vector3d(1, 0, 0) - centre_point.x() * centre_point).normalized();
  }
  Eigen::Vector3d e2() const { return centre_point.cross(e1()); }

  Eigen::Vector3d on_sphere(double theta, double distance) const {
    const Eigen::Vector3d direction = std::cos(theta) * e1() + std::sin(theta) * e2();
    return std::cos(distance) * centre_point + std::sin(distance) * direction;
  }
  double theta(int i) const {
    return 2.0 * std::numbers::pi * (i + 0.3 * std::sin(2.7 * i + 1.0) / 2.0) / valence;
  }
  double rho(int i) const { return 1.0 + 0.3 * std::cos(1.9 * i + 0.4); }

  VertexStar star() const {
    VertexStar result{centre_point, {}, std::nullopt};
    for (int i = 0; i < valence; ++i) result.neighbours.push_back(on_sphere(theta(i), h * rho(i)));
    return result;
  }
  // Eq. 12 input with the quad diagonal d_i = [[v_i + v_j - v]] and neighbour tangents projected
  // with the exact sphere normals at v_i and v_j.
  std::vector<SectorNeighbourTangents> sector_tangents() const {
    const VertexStar s = star();
    std::vector<SectorNeighbourTangents> sectors;
    for (int i = 0; i < valence; ++i) {
      const Eigen::Vector3d& vi = s.neighbours[i];
      const Eigen::Vector3d& vj = s.neighbours[(i + 1) % valence];
      const Eigen::Vector3d d = (vi + vj - s.position).normalized();
      const auto tangent_at = [](const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
        return Eigen::Vector3d((q - p) - (q - p).dot(p) * p);
      };
      sectors.push_back({tangent_at(vj, d), tangent_at(vi, d)});
    }
    return sectors;
  }
};

}  // namespace meshspline::coons::testing
