#pragma once
// z = (x^2 + y^2) / (2 r) on [-a, a]^2: a surface whose normal and curvatures are known in
// closed form everywhere.
#include "meshspline/patch_set.hpp"

namespace meshspline::render {

inline constexpr double kRadius = 0.8;  // r: curvature 1/r at the apex
inline constexpr double kHalfWidth = 1.0;

// z = (x^2 + y^2) / (2 r) on [-a, a]^2 as one biquadratic Bezier patch, u = x and v = y: the
// Bezier coefficients of x^2 on [-a, a] are a^2, -a^2, a^2.
inline PatchSet paraboloid() {
  const double a = kHalfWidth;
  const double coordinate[3] = {-a, 0.0, a};
  const double square[3] = {a * a, -a * a, a * a};
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      points.emplace_back(coordinate[i], coordinate[j], (square[i] + square[j]) / (2 * kRadius));
    }
  }
  PatchSet set;
  set.method = "paraboloid";
  set.patches.push_back(
      {BSplineSurface(2, 2, {-a, -a, -a, a, a, a}, {-a, -a, -a, a, a, a}, 3, 3, points),
       FaceId(0),
       {},
       {},
       {}});
  return set;
}

}  // namespace meshspline::render
