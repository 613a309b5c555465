#pragma once
// Which patch sides meet, found from geometry alone: for surfaces whose faces are not sewn
// (read from STEP or IGES) and as a check on a PatchSet's own adjacency.
#include <vector>

#include "meshspline/patch_set.hpp"

namespace meshspline {

struct BoundaryMatch {
  PatchAdjacency sides;
  // true: t along sides.a meets 1 - t along sides.b (consistent orientation); false: t meets t.
  bool reversed = true;
};

struct BoundaryMatching {
  std::vector<BoundaryMatch> matches;           // sides that meet exactly one other side
  std::vector<PatchBoundary> unmatched;         // sides that meet none
  std::vector<PatchBoundary> multiply_matched;  // sides that meet two or more
  std::vector<PatchBoundary> degenerate;        // collapsed sides (one point): no boundary
};

// Samples of every side at kMatchSamples points; two sides match when all their samples
// coincide within tolerance (a length), forwards or backwards. A side whose samples all lie
// within tolerance of its first is degenerate. Candidates are found by hashing side midpoints,
// so the cost grows linearly with the number of patches. Lists are in patch and side order.
inline constexpr int kMatchSamples = 9;
BoundaryMatching match_boundaries(const PatchSet& patches, double tolerance);

// True when all kMatchSamples samples of the side lie within tolerance of its first.
bool is_degenerate_side(const BSplineSurface& surface, PatchSide side, double tolerance);

}  // namespace meshspline
