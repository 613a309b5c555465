#pragma once
// The edges of a polygon soup: every face side, grouped by the unordered vertex pair it joins.
// Validation and PolyMesh construction both work from this (a sort, not a map, so that
// meshes with 10^5+ faces are read quickly).
#include <cstdint>
#include <vector>

#include "meshspline/mesh_soup.hpp"

namespace meshspline::mesh {

struct FaceSide {
  VertexId tail;
  VertexId head;
  FaceId face;
  std::int32_t corner;  // the side runs from corner `corner` to the next one of `face`
};

struct SoupEdges {
  // Sides sorted by (min vertex, max vertex, face, corner); edge e owns
  // sides[offsets[e] .. offsets[e + 1]). Sides with tail == head are left out.
  std::vector<FaceSide> sides;
  std::vector<std::size_t> offsets;

  std::size_t num_edges() const { return offsets.size() - 1; }
  std::size_t num_sides(std::size_t e) const { return offsets[e + 1] - offsets[e]; }
  const FaceSide& side(std::size_t e, std::size_t k) const { return sides[offsets[e] + k]; }
};

SoupEdges soup_edges(const PolygonSoup& soup);

// Corner k of face f has the flat index corner_offsets(soup)[f] + k; the last entry is the
// number of corners.
std::vector<std::size_t> corner_offsets(const PolygonSoup& soup);

// used[v]: some face has vertex v as a corner.
std::vector<bool> used_vertices(const PolygonSoup& soup);

// Union-find over dense indices, with path halving.
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n);
  std::size_t find(std::size_t i);
  void unite(std::size_t a, std::size_t b);

 private:
  std::vector<std::size_t> parent_;
};

}  // namespace meshspline::mesh
