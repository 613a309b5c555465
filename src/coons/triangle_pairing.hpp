#pragma once
// Pairs of triangles merged into quads before the quadrangulation (seed 000 Sec. 5.1 makes three
// quads of every triangle, around a centre of valence 3, and on a mesh of triangles every vertex
// is extraordinary). Two triangles across an edge become one quad where its corners are all
// within kMaxPairSkew of a right angle (in space), the triangles' normals within kMaxPairFold of
// each other, and both ends of the edge keep valence 3 or more: the best-shaped pairs first,
// then augmenting paths that pair one more triangle each (a greedy matching, not a maximum one:
// the quads of a torus split along their diagonals all come back, not all of
// spot_quadrangulated's). docs/coons.md, "Where we depart".
#include <numbers>
#include <set>
#include <vector>

#include "meshspline/ids.hpp"
#include "meshspline/mesh.hpp"

namespace meshspline::coons {

inline constexpr double kMaxPairSkew = 40.0 * std::numbers::pi / 180.0;
inline constexpr double kMaxPairFold = 30.0 * std::numbers::pi / 180.0;

struct PairedMesh {
  PolyMesh mesh;                     // the same vertices; paired triangles are one quad
  std::vector<FaceId> source_face;   // per face: the input face (the first of a pair)
  std::vector<EdgeId> source_edge;   // per edge: the input edge
  std::vector<EdgeId> removed_edge;  // per face: the input edge between its pair, or invalid
};

// The pairing, with the triangles across the `excluded` input edges left apart.
PairedMesh pair_triangles(const PolyMesh& mesh, const std::set<EdgeId>& excluded = {});

}  // namespace meshspline::coons
