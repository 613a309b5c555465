#include "clough_tocher/triangle_locator.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace meshspline::clough_tocher {
namespace {

Eigen::Vector3d barycentric_2d(const std::array<Eigen::Vector2d, 3>& t, const Eigen::Vector2d& x) {
  Eigen::Matrix2d m;
  m << t[1] - t[0], t[2] - t[0];
  const Eigen::Vector2d l = m.inverse() * (x - t[0]);
  return {1.0 - l.x() - l.y(), l.x(), l.y()};
}

}  // namespace

TriangleLocator::TriangleLocator(std::vector<std::array<Eigen::Vector2d, 3>> triangles)
    : triangles_(std::move(triangles)) {
  if (triangles_.empty()) return;
  Eigen::Vector2d lo = triangles_[0][0], hi = lo;
  for (const auto& t : triangles_)
    for (const auto& p : t) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Eigen::Vector2d size = (hi - lo).cwiseMax(1e-300);
  const double n = std::max(1.0, std::sqrt(static_cast<double>(triangles_.size())));
  const double aspect = size.x() / size.y();
  columns_ = std::clamp(static_cast<int>(std::ceil(n * std::sqrt(aspect))), 1, 4096);
  rows_ = std::clamp(static_cast<int>(std::ceil(n / std::sqrt(aspect))), 1, 4096);
  origin_ = lo;
  cell_ = Eigen::Vector2d(size.x() / columns_, size.y() / rows_);
  buckets_.assign(static_cast<std::size_t>(columns_ * rows_), {});
  for (std::size_t i = 0; i < triangles_.size(); ++i) {
    Eigen::Vector2d a = triangles_[i][0], b = a;
    for (const auto& p : triangles_[i]) a = a.cwiseMin(p), b = b.cwiseMax(p);
    const int c0 = std::clamp(static_cast<int>((a.x() - origin_.x()) / cell_.x()), 0, columns_ - 1);
    const int c1 = std::clamp(static_cast<int>((b.x() - origin_.x()) / cell_.x()), 0, columns_ - 1);
    const int r0 = std::clamp(static_cast<int>((a.y() - origin_.y()) / cell_.y()), 0, rows_ - 1);
    const int r1 = std::clamp(static_cast<int>((b.y() - origin_.y()) / cell_.y()), 0, rows_ - 1);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c)
        buckets_[static_cast<std::size_t>(r * columns_ + c)].push_back(static_cast<int>(i));
  }
}

std::optional<Location> TriangleLocator::locate(const Eigen::Vector2d& x) const {
  if (triangles_.empty()) return std::nullopt;
  const double fc = (x.x() - origin_.x()) / cell_.x(), fr = (x.y() - origin_.y()) / cell_.y();
  if (!(fc >= -1e-9 && fr >= -1e-9 && fc <= columns_ + 1e-9 && fr <= rows_ + 1e-9))
    return std::nullopt;
  const int c = std::clamp(static_cast<int>(fc), 0, columns_ - 1);
  const int r = std::clamp(static_cast<int>(fr), 0, rows_ - 1);
  std::optional<Location> best;
  for (int i : buckets_[static_cast<std::size_t>(r * columns_ + c)]) {
    const Eigen::Vector3d l = barycentric_2d(triangles_[static_cast<std::size_t>(i)], x);
    if (l.minCoeff() >= -1e-12 && (!best || l.minCoeff() > best->barycentric.minCoeff()))
      best = Location{i, l};
  }
  return best;
}

}  // namespace meshspline::clough_tocher
