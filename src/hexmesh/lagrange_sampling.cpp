#include "hexmesh/lagrange_sampling.hpp"

#include <algorithm>
#include <map>
#include <utility>

namespace meshspline::hexmesh {

LagrangeHexMesh sample_lagrange(const HexMesh& mesh, std::span<const TransfiniteHex> elements,
                                int order) {
  LagrangeHexMesh result;
  result.order = order;
  // A node is named by its trilinear weights on the mesh nodes, order^3 w_c an integer:
  // the same point of a shared vertex, edge or face has the same weights in every hex.
  std::map<std::vector<std::pair<int, int>>, std::size_t> node_of;
  for (std::size_t h = 0; h < elements.size(); ++h) {
    std::vector<std::size_t>& element = result.elements.emplace_back();
    for (int k = 0; k <= order; ++k) {
      for (int j = 0; j <= order; ++j) {
        for (int i = 0; i <= order; ++i) {
          std::vector<std::pair<int, int>> weights;
          for (int c = 0; c < 8; ++c) {
            const int w =
                ((c & 1) ? i : order - i) * ((c & 2) ? j : order - j) * ((c & 4) ? k : order - k);
            if (w != 0)
              weights.emplace_back(
                  mesh.hexes[h][static_cast<std::size_t>(kHexCorner[static_cast<std::size_t>(c)])],
                  w);
          }
          std::sort(weights.begin(), weights.end());
          const auto [it, added] = node_of.emplace(std::move(weights), result.nodes.size());
          if (added) {
            const Eigen::Vector3d reference = Eigen::Vector3d(i, j, k) / order;
            result.nodes.push_back(evaluate(elements[h], reference).position);
          }
          element.push_back(it->second);
        }
      }
    }
  }
  return result;
}

}  // namespace meshspline::hexmesh
