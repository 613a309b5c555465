#include "analysis/point_grid.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace meshspline::analysis {

PointGrid::PointGrid(std::span<const Eigen::Vector3d> points, double cell_size)
    : points_(points), cell_size_(cell_size), origin_(Eigen::Vector3d::Zero()) {
  assert(cell_size > 0);
  if (!points.empty()) {
    origin_ = points[0];
    for (const Eigen::Vector3d& p : points) origin_ = origin_.cwiseMin(p);
  }
  sorted_.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    sorted_.emplace_back(cell_of(points[i]), static_cast<int>(i));
  }
  std::sort(sorted_.begin(), sorted_.end());
}

PointGrid::Cell PointGrid::cell_of(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d c = ((p - origin_) / cell_size_).array().floor();
  return {static_cast<std::int64_t>(c.x()), static_cast<std::int64_t>(c.y()),
          static_cast<std::int64_t>(c.z())};
}

std::vector<int> PointGrid::within(const Eigen::Vector3d& query, double radius) const {
  assert(radius <= cell_size_);
  std::vector<int> found;
  const Cell centre = cell_of(query);
  for (std::int64_t dx = -1; dx <= 1; ++dx) {
    for (std::int64_t dy = -1; dy <= 1; ++dy) {
      for (std::int64_t dz = -1; dz <= 1; ++dz) {
        const Cell cell{centre[0] + dx, centre[1] + dy, centre[2] + dz};
        auto it = std::lower_bound(sorted_.begin(), sorted_.end(), std::make_pair(cell, -1));
        for (; it != sorted_.end() && it->first == cell; ++it) {
          if ((points_[static_cast<std::size_t>(it->second)] - query).norm() <= radius) {
            found.push_back(it->second);
          }
        }
      }
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace meshspline::analysis
