#pragma once
// Edge flips that remove caps from triangle meshes before the triangles are paired and
// quadrangulated. A cap is a triangle with one angle near pi (a vertex nearly on the opposite
// side); Sec. 5.1 of seed 000 makes three quads of it, two of them slivers with the cap's small
// angles, and the G2 patches on those pinch (kh of thousands on bob_small). The edge opposite
// an angle of kMinCapAngle or more is flipped where the two triangles on its sides lie within
// kMaxFlipFold of each other (before and after the flip) and the flip raises the smallest angle
// of the two (the max-min angle rule of Delaunay triangulations, in space), and both its ends
// keep three edges or more. The vertices stay,
// so the surface still interpolates every input vertex. Each flip raises the smallest angle of
// the triangles it changes, so the sorted angles of the mesh rise lexicographically and the
// flips end. docs/coons.md, "Where we depart".
#include <numbers>
#include <vector>

#include "meshspline/ids.hpp"
#include "meshspline/mesh.hpp"

namespace meshspline::coons {

inline constexpr double kMinCapAngle = 120.0 * std::numbers::pi / 180.0;
inline constexpr double kMaxFlipFold = 45.0 * std::numbers::pi / 180.0;

struct FlippedMesh {
  PolyMesh mesh;                    // the same vertices and number of faces
  std::vector<FaceId> source_face;  // per face: the input face, invalid for a flipped triangle
  std::vector<EdgeId> source_edge;  // per edge: the input edge, invalid for a flipped one
  int flips = 0;
};

FlippedMesh flip_caps(const PolyMesh& mesh);

}  // namespace meshspline::coons
