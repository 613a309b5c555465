#include "mesh/coincident_vertices.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "mesh/soup_edges.hpp"

namespace meshspline::mesh {

std::vector<VertexId> coincident_vertices(const std::vector<Eigen::Vector3d>& positions,
                                          const std::vector<bool>& use, double tolerance) {
  using Cell = std::array<std::int64_t, 3>;
  const std::size_t n = positions.size();
  Eigen::Vector3d origin = Eigen::Vector3d::Constant(INFINITY);
  for (std::size_t v = 0; v < n; ++v) {
    if (use[v]) origin = origin.cwiseMin(positions[v]);
  }
  // Cells of size `tolerance` (positive, so that the cell index is finite): coinciding
  // vertices lie in the same or a neighbouring cell.
  const double size = std::max(tolerance, 1e-300);
  std::vector<std::pair<Cell, std::size_t>> cells;
  for (std::size_t v = 0; v < n; ++v) {
    if (!use[v]) continue;
    Eigen::Vector3d c = ((positions[v] - origin) / size).array().floor();
    cells.push_back({Cell{static_cast<std::int64_t>(c.x()), static_cast<std::int64_t>(c.y()),
                          static_cast<std::int64_t>(c.z())},
                     v});
  }
  std::sort(cells.begin(), cells.end());

  DisjointSets sets(n);
  for (const auto& [cell, v] : cells) {
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const Cell near{cell[0] + dx, cell[1] + dy, cell[2] + dz};
          auto it =
              std::lower_bound(cells.begin(), cells.end(), std::make_pair(near, std::size_t{0}));
          for (; it != cells.end() && it->first == near; ++it) {
            if (it->second != v && (positions[it->second] - positions[v]).norm() <= tolerance) {
              sets.unite(v, it->second);
            }
          }
        }
      }
    }
  }
  std::vector<VertexId> representative(n);
  for (std::size_t v = 0; v < n; ++v) representative[v] = VertexId(sets.find(v));
  return representative;
}

}  // namespace meshspline::mesh
