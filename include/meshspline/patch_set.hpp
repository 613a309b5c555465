#pragma once
// The result of every method: spline patches, where each came from in the input mesh,
// and which patch boundary meets which.
#include <array>
#include <string>
#include <vector>

#include "meshspline/bspline_surface.hpp"
#include "meshspline/ids.hpp"

namespace meshspline {

// The four sides of a patch, counter-clockwise seen from the side its normal S_u x S_v
// points to: kSouth v = v_start (u increasing), kEast u = u_end (v increasing),
// kNorth v = v_end (u decreasing), kWest u = u_start (v decreasing). Corner k is where
// side k starts: (u_start, v_start), (u_end, v_start), (u_end, v_end), (u_start, v_end).
enum class PatchSide { kSouth = 0, kEast = 1, kNorth = 2, kWest = 3 };

struct Patch {
  BSplineSurface surface;
  FaceId face;                      // mesh face it was built for (before quadrangulation)
  std::array<VertexId, 4> corners;  // mesh vertex at each corner; invalid where the corner
                                    // is a vertex the method added (n-gon centre, T split)
  std::array<EdgeId, 4> edges;      // mesh edge along each side; invalid where added
  // Where the patch stands on part of a polygon of mesh vertices that is no mesh face: a pair of
  // triangles merged into a quad and cut into four (face is the first triangle, if an input
  // face) or a triangle made by flipping the edge of a cap (face invalid), docs/coons.md. Its
  // corners counter-clockwise, invalid after the last. All invalid otherwise.
  std::array<VertexId, 4> face_corners;
};

struct PatchBoundary {
  PatchId patch;
  PatchSide side;
};

// Two patch sides that meet. Both are traversed in their own counter-clockwise direction,
// so on consistently oriented input parameter t along a.side meets 1 - t along b.side.
struct PatchAdjacency {
  PatchBoundary a;
  PatchBoundary b;
};

struct PatchSet {
  std::string method;  // "g2", "g1", "biquartic", "bicubic", "ct", ...
  std::vector<Patch> patches;
  std::vector<PatchAdjacency> adjacency;
};

}  // namespace meshspline
