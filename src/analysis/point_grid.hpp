#pragma once
// A uniform grid over a point set for finding the points within a distance of a query, in
// time proportional to the points in the 27 cells around it.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace meshspline::analysis {

class PointGrid {
 public:
  // cell_size > 0; queries with a radius up to cell_size find every point in range.
  PointGrid(std::span<const Eigen::Vector3d> points, double cell_size);

  // Indices of the points within radius of query (radius <= cell size), ascending.
  std::vector<int> within(const Eigen::Vector3d& query, double radius) const;

 private:
  using Cell = std::array<std::int64_t, 3>;
  Cell cell_of(const Eigen::Vector3d& p) const;

  std::span<const Eigen::Vector3d> points_;
  double cell_size_;
  Eigen::Vector3d origin_;
  std::vector<std::pair<Cell, int>> sorted_;  // (cell, point index), sorted
};

}  // namespace meshspline::analysis
