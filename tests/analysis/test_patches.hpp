#pragma once
// Patches built by hand for the analysis tests: Bezier patches from control nets and their
// de Casteljau subdivision (computed here, independently of the library).
#include <Eigen/Core>
#include <cmath>
#include <random>
#include <vector>

#include "meshspline/bspline_surface.hpp"
#include "meshspline/patch_set.hpp"

namespace meshspline::testing {

// Control net net[i][j], i along u (degree_u + 1 rows), j along v.
using Net = std::vector<std::vector<Eigen::Vector3d>>;

inline std::vector<double> bezier_knots(int degree) {
  std::vector<double> knots(static_cast<std::size_t>(degree + 1), 0.0);
  knots.resize(static_cast<std::size_t>(2 * degree + 2), 1.0);
  return knots;
}

inline BSplineSurface bezier_patch(const Net& net) {
  const int pu = static_cast<int>(net.size()) - 1;
  const int pv = static_cast<int>(net[0].size()) - 1;
  std::vector<Eigen::Vector3d> points;
  for (const auto& row : net) points.insert(points.end(), row.begin(), row.end());
  return BSplineSurface(pu, pv, bezier_knots(pu), bezier_knots(pv), pu + 1, pv + 1, points);
}

inline Net net_of(const BSplineSurface& s) {
  Net net(static_cast<std::size_t>(s.count_u()));
  for (int i = 0; i < s.count_u(); ++i) {
    for (int j = 0; j < s.count_v(); ++j) net[i].push_back(s.control_point(i, j));
  }
  return net;
}

// de Casteljau split of a Bezier curve's control polygon at parameter s.
inline std::pair<std::vector<Eigen::Vector3d>, std::vector<Eigen::Vector3d>> split_polygon(
    std::vector<Eigen::Vector3d> p, double s) {
  const std::size_t n = p.size();
  std::vector<Eigen::Vector3d> left(n), right(n);
  for (std::size_t level = 0; level < n; ++level) {
    left[level] = p[0];
    right[n - 1 - level] = p[n - 1 - level];
    for (std::size_t k = 0; k + 1 < n - level; ++k) p[k] = (1 - s) * p[k] + s * p[k + 1];
  }
  return {left, right};
}

// The two halves u <= s and u >= s of a Bezier patch, each on [0, 1]^2.
inline std::pair<Net, Net> split_u(const Net& net, double s) {
  const std::size_t rows = net.size();
  const std::size_t cols = net[0].size();
  Net left(rows, std::vector<Eigen::Vector3d>(cols)), right = left;
  for (std::size_t j = 0; j < cols; ++j) {
    std::vector<Eigen::Vector3d> column(rows);
    for (std::size_t i = 0; i < rows; ++i) column[i] = net[i][j];
    const auto [l, r] = split_polygon(column, s);
    for (std::size_t i = 0; i < rows; ++i) {
      left[i][j] = l[i];
      right[i][j] = r[i];
    }
  }
  return {left, right};
}

inline Net transpose(const Net& net) {
  Net t(net[0].size(), std::vector<Eigen::Vector3d>(net.size()));
  for (std::size_t i = 0; i < net.size(); ++i) {
    for (std::size_t j = 0; j < net[0].size(); ++j) t[j][i] = net[i][j];
  }
  return t;
}

inline std::pair<Net, Net> split_v(const Net& net, double s) {
  const auto [low, high] = split_u(transpose(net), s);
  return {transpose(low), transpose(high)};
}

// A wavy bicubic net over [0, 1]^2 with seeded random heights: a generic smooth surface.
inline Net random_bicubic(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> height(-0.3, 0.3);
  Net net(4, std::vector<Eigen::Vector3d>(4));
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) net[i][j] = Eigen::Vector3d(i / 3.0, j / 3.0, height(rng));
  }
  return net;
}

inline Patch patch_of(const BSplineSurface& surface) {
  Patch patch;
  patch.surface = surface;
  return patch;
}

inline PatchAdjacency meet(int patch_a, PatchSide a, int patch_b, PatchSide b) {
  return {{PatchId(patch_a), a}, {PatchId(patch_b), b}};
}

}  // namespace meshspline::testing
