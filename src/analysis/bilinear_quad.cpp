#include "analysis/bilinear_quad.hpp"

#include <algorithm>
#include <cmath>

namespace meshspline::analysis {
namespace {

using Eigen::Vector3d;

double segment_distance(const Vector3d& a, const Vector3d& b, const Vector3d& p) {
  const Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

Vector3d point_at(const BilinearQuad& q, double s, double t) {
  const auto& [a, b, c, d] = q.corners;
  return (1 - s) * (1 - t) * a + s * (1 - t) * b + s * t * c + (1 - s) * t * d;
}

// Newton's method on |B(s, t) - p|^2 / 2 with the exact Hessian (B_ss = B_tt = 0), falling back to
// Gauss-Newton where that Hessian is not positive definite; each step clamped to the domain.
double interior_distance(const BilinearQuad& q, const Vector3d& p) {
  const auto& [a, b, c, d] = q.corners;
  double best_s = 0.5, best_t = 0.5, best = (point_at(q, 0.5, 0.5) - p).squaredNorm();
  for (const double s : {1.0 / 6, 0.5, 5.0 / 6}) {
    for (const double t : {1.0 / 6, 0.5, 5.0 / 6}) {
      const double d2 = (point_at(q, s, t) - p).squaredNorm();
      if (d2 < best) best = d2, best_s = s, best_t = t;
    }
  }
  double s = best_s, t = best_t;
  const Vector3d bst = a - b + c - d;
  for (int iteration = 0; iteration < 20; ++iteration) {
    const Vector3d r = point_at(q, s, t) - p;
    const Vector3d bs = (1 - t) * (b - a) + t * (c - d);
    const Vector3d bt = (1 - s) * (d - a) + s * (c - b);
    const Eigen::Vector2d g(bs.dot(r), bt.dot(r));
    Eigen::Matrix2d h;
    h << bs.dot(bs), bs.dot(bt) + bst.dot(r), bs.dot(bt) + bst.dot(r), bt.dot(bt);
    const auto determinant = [&] { return h(0, 0) * h(1, 1) - h(0, 1) * h(1, 0); };
    if (determinant() <= 0 || h(0, 0) <= 0) h(0, 1) = h(1, 0) = bs.dot(bt);
    if (!(determinant() > 0)) break;
    const Eigen::Vector2d step =
        -Eigen::Vector2d(h(1, 1) * g.x() - h(0, 1) * g.y(), h(0, 0) * g.y() - h(0, 1) * g.x()) /
        determinant();
    const double s_next = std::clamp(s + step.x(), 0.0, 1.0);
    const double t_next = std::clamp(t + step.y(), 0.0, 1.0);
    const bool done = std::abs(s_next - s) + std::abs(t_next - t) < 1e-13;
    s = s_next;
    t = t_next;
    if (done) break;
  }
  return std::min(std::sqrt(best), (point_at(q, s, t) - p).norm());
}

}  // namespace

double distance_to(const BilinearQuad& quad, const Vector3d& p) {
  double distance = interior_distance(quad, p);
  for (int k = 0; k < 4; ++k)
    distance = std::min(distance, segment_distance(quad.corners[k], quad.corners[(k + 1) % 4], p));
  return distance;
}

double largest_distance(std::span<const Vector3d> points) {
  double largest = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = i + 1; j < points.size(); ++j)
      largest = std::max(largest, (points[i] - points[j]).norm());
  }
  return largest;
}

}  // namespace meshspline::analysis
