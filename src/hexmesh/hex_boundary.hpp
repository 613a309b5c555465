#pragma once
// The boundary of a hex mesh: the faces used by one hex only, as a closed quad surface
// oriented outwards (the hexes' faces seen from outside), with the hex face each came from.
#include <array>
#include <vector>

#include "hexmesh/hex_mesh.hpp"
#include "meshspline/mesh.hpp"

namespace meshspline::hexmesh {

// Face 2 d + a of the reference cube [0, 1]^3 is its side x_d = a; its parameters (s, t) are
// the other two coordinates in increasing axis order.
struct HexFace {
  std::size_t hex = 0;
  int face = 0;  // 2 d + a
};

// The corners of face 2 d + a of the reference cube at (s, t) = (0,0), (1,0), (1,1), (0,1), as
// indices c = i + 2 j + 4 k of corner (i, j, k).
std::array<int, 4> hex_face_corners(int face);

struct HexBoundary {
  PolyMesh surface;                 // quads, counter-clockwise seen from outside
  std::vector<HexFace> source;      // per surface face
  std::vector<int> surface_vertex;  // per mesh node: its surface vertex, -1 for interior nodes
};

// Throws InputError naming the face (its nodes) used by more than two hexes, or the surface
// edge or vertex where the boundary is not a closed manifold (a non-conforming mesh).
HexBoundary extract_boundary(const HexMesh& mesh);

}  // namespace meshspline::hexmesh
