#include "mesh/unused_vertices.hpp"

#include <vector>

#include "mesh/soup_edges.hpp"

namespace meshspline::mesh {

PolygonSoup without_unused_vertices(PolygonSoup soup) {
  const std::vector<bool> used = used_vertices(soup);
  std::vector<VertexId> renumbered(soup.positions.size());
  std::size_t kept = 0;
  for (std::size_t v = 0; v < soup.positions.size(); ++v) {
    if (!used[v]) continue;
    renumbered[v] = VertexId(kept);
    soup.positions[kept] = soup.positions[v];
    if (!soup.vertex_lines.empty()) soup.vertex_lines[kept] = soup.vertex_lines[v];
    ++kept;
  }
  soup.positions.resize(kept);
  if (!soup.vertex_lines.empty()) soup.vertex_lines.resize(kept);
  for (auto& face : soup.faces) {
    for (VertexId& v : face) v = renumbered[v.index()];
  }
  return soup;
}

}  // namespace meshspline::mesh
