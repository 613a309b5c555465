#pragma once
// Vertex stars sampled from an exact torus on a (u, v) parameter grid of spacing h, with the
// true derivatives of the edge curves c(t) = X(g + t h d) that the structural derivatives of
// seed 000 Sec. 4 estimate. Edge directions, counter-clockwise around the outward normal:
// +u, +v, -u, -v; sector i lies between direction i and direction i+1.
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <vector>

#include "coons/vertex_frame.hpp"
#include "coons/vertex_jets.hpp"
#include "coons/vertex_star.hpp"

namespace meshspline::coons::testing {

struct TorusGrid {
  double major = 2.0;
  double minor = 1.0;
  double h = 0.1;

  static constexpr std::array<std::array<int, 2>, 4> kDirections = {
      {{1, 0}, {0, 1}, {-1, 0}, {0, -1}}};

  Eigen::Vector3d point(double u, double v) const {
    const double ring = major + minor * std::cos(v);
    return {ring * std::cos(u), ring * std::sin(u), minor * std::sin(v)};
  }
  Eigen::Vector3d normal(double u, double v) const {
    return {std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v)};
  }
  Eigen::Vector3d du(double u, double v) const {
    const double ring = major + minor * std::cos(v);
    return {-ring * std::sin(u), ring * std::cos(u), 0.0};
  }
  Eigen::Vector3d dv(double u, double v) const {
    return {-minor * std::sin(v) * std::cos(u), -minor * std::sin(v) * std::sin(u),
            minor * std::cos(v)};
  }
  Eigen::Vector3d duu(double u, double v) const {
    const double ring = major + minor * std::cos(v);
    return {-ring * std::cos(u), -ring * std::sin(u), 0.0};
  }
  Eigen::Vector3d duv(double u, double v) const {
    return {minor * std::sin(v) * std::sin(u), -minor * std::sin(v) * std::cos(u), 0.0};
  }
  Eigen::Vector3d dvv(double u, double v) const {
    return {-minor * std::cos(v) * std::cos(u), -minor * std::cos(v) * std::sin(u),
            -minor * std::sin(v)};
  }

  VertexStar star(double u, double v) const {
    VertexStar result{point(u, v), {}, std::nullopt};
    for (const auto& d : kDirections)
      result.neighbours.push_back(point(u + h * d[0], v + h * d[1]));
    return result;
  }
  // True c'(0) of the edge curve in direction i.
  Eigen::Vector3d edge_tangent(double u, double v, int i) const {
    const auto& d = kDirections[i];
    return h * (d[0] * du(u, v) + d[1] * dv(u, v));
  }
  // True second derivative of X(g + h (s d_a + t d_b)) in s and t at 0.
  Eigen::Vector3d second_derivative(double u, double v, int a, int b) const {
    const auto& da = kDirections[a];
    const auto& db = kDirections[b];
    return h * h *
           (da[0] * db[0] * duu(u, v) + (da[0] * db[1] + da[1] * db[0]) * duv(u, v) +
            da[1] * db[1] * dvv(u, v));
  }
  // Eq. 12 input: structural tangents of the neighbours along their edges towards the diagonal.
  std::vector<SectorNeighbourTangents> sector_tangents(double u, double v,
                                                       const TangentOptions& options) const {
    std::vector<SectorNeighbourTangents> sectors;
    for (int i = 0; i < 4; ++i) {
      const int j = (i + 1) % 4;
      const auto& di = kDirections[i];
      const auto& dj = kDirections[j];
      const VertexFrame at_vi = vertex_frame(star(u + h * di[0], v + h * di[1]), options);
      const VertexFrame at_vj = vertex_frame(star(u + h * dj[0], v + h * dj[1]), options);
      sectors.push_back({at_vj.tangents[i], at_vi.tangents[j]});
    }
    return sectors;
  }
};

}  // namespace meshspline::coons::testing
