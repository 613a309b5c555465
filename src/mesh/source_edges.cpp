#include "mesh/source_edges.hpp"

#include <algorithm>
#include <map>
#include <utility>

namespace meshspline::mesh {

std::vector<EdgeId> source_edges(const PolyMesh& mesh, const PolyMesh& source) {
  const auto ends = [](const PolyMesh& m, EdgeId e) -> std::pair<int, int> {
    const HalfedgeId h = m.halfedge(e);
    const int a = m.tail(h).value, b = m.head(h).value;
    return {std::min(a, b), std::max(a, b)};
  };
  std::map<std::pair<int, int>, EdgeId> by_ends;
  for (std::size_t e = 0; e < source.num_edges(); ++e) by_ends[ends(source, EdgeId(e))] = EdgeId(e);
  std::vector<EdgeId> result;
  result.reserve(mesh.num_edges());
  for (std::size_t e = 0; e < mesh.num_edges(); ++e) {
    const auto found = by_ends.find(ends(mesh, EdgeId(e)));
    result.push_back(found == by_ends.end() ? EdgeId() : found->second);
  }
  return result;
}

}  // namespace meshspline::mesh
