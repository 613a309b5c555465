#pragma once
// The bilinear patch of four points and the distance of a point from it, the reference surface
// the fidelity measure compares a patch with (docs/measuring-smoothness.md, "Shape").
#include <Eigen/Core>
#include <array>
#include <span>

namespace meshspline::analysis {

// B(s, t) = (1 - s)(1 - t) a + s (1 - t) b + s t c + (1 - s) t d on [0, 1]^2, corners a, b, c,
// d in cyclic order.
struct BilinearQuad {
  std::array<Eigen::Vector3d, 4> corners;
};

// The distance from p to the closest point of the quad: the least of the distances to its four
// sides (straight segments) and to the interior point Newton's method reaches from the best of a
// 3 x 3 grid of starts, clamped to the domain.
double distance_to(const BilinearQuad& quad, const Eigen::Vector3d& p);

// The largest distance between two of the points.
double largest_distance(std::span<const Eigen::Vector3d> points);

}  // namespace meshspline::analysis
