#include "mesh/soup_edges.hpp"

#include <algorithm>
#include <numeric>
#include <tuple>

namespace meshspline::mesh {

SoupEdges soup_edges(const PolygonSoup& soup) {
  SoupEdges edges;
  std::size_t count = 0;
  for (const auto& face : soup.faces) count += face.size();
  edges.sides.reserve(count);
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    const auto& face = soup.faces[f];
    for (std::size_t k = 0; k < face.size(); ++k) {
      VertexId a = face[k];
      VertexId b = face[(k + 1) % face.size()];
      if (a != b) edges.sides.push_back({a, b, FaceId(f), static_cast<std::int32_t>(k)});
    }
  }
  auto pair = [](const FaceSide& s) {
    return std::make_pair(std::min(s.tail, s.head), std::max(s.tail, s.head));
  };
  std::sort(edges.sides.begin(), edges.sides.end(), [&](const FaceSide& x, const FaceSide& y) {
    return std::make_tuple(pair(x), x.face, x.corner) < std::make_tuple(pair(y), y.face, y.corner);
  });
  edges.offsets.push_back(0);
  for (std::size_t i = 1; i <= edges.sides.size(); ++i) {
    if (i == edges.sides.size() || pair(edges.sides[i]) != pair(edges.sides[i - 1])) {
      edges.offsets.push_back(i);
    }
  }
  return edges;
}

std::vector<std::size_t> corner_offsets(const PolygonSoup& soup) {
  std::vector<std::size_t> offsets(soup.faces.size() + 1, 0);
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    offsets[f + 1] = offsets[f] + soup.faces[f].size();
  }
  return offsets;
}

std::vector<bool> used_vertices(const PolygonSoup& soup) {
  std::vector<bool> used(soup.positions.size(), false);
  for (const auto& face : soup.faces) {
    for (VertexId v : face) used[v.index()] = true;
  }
  return used;
}

DisjointSets::DisjointSets(std::size_t n) : parent_(n) {
  std::iota(parent_.begin(), parent_.end(), std::size_t{0});
}

std::size_t DisjointSets::find(std::size_t i) {
  while (parent_[i] != i) {
    parent_[i] = parent_[parent_[i]];
    i = parent_[i];
  }
  return i;
}

void DisjointSets::unite(std::size_t a, std::size_t b) {
  a = find(a);
  b = find(b);
  if (a == b) return;
  if (a < b) std::swap(a, b);
  parent_[a] = b;
}

}  // namespace meshspline::mesh
