#pragma once
// Where a PatchSet meets itself: pairs of patches that meet away from the boundaries they share,
// and patches that meet themselves, found on a tessellation of every patch that is provably
// within tolerance * h of the surface (h = the largest distance between the patch's corners),
// with exact triangle-triangle tests (CGAL, Epick).
//
// What touches legitimately is left out: triangles of one patch in the same or touching grid
// cells, and, for two patches that share a side (PatchSet::adjacency; without one, the sides
// that match_boundaries pairs within 1e-6 D) or a corner point, or for one patch with a
// collapsed side, triangles that meet only within 4 tolerance * h of those shared points (both
// tessellations are within tolerance * h of the shared curve there, so where they cross each other
// near it is rounding of the tessellation, not of the surface). So a crossing is found wherever
// each surface passes more than 2 tolerance * h through the other (for neighbours: further than 4
// tolerance * h from what they share), and a pair reported comes within 2 tolerance * h of meeting.
// The default, 1% of h, takes a few hundred triangles per fair patch (a sphere's patch of angular
// size a needs about sqrt(2 a / tolerance) segments a side) and resolves any fold or crossing
// deeper than 2% of its face.
#include <Eigen/Core>
#include <vector>

#include "meshspline/ids.hpp"
#include "meshspline/patch_set.hpp"

namespace meshspline {

struct SelfIntersectionOptions {
  double tolerance = 1e-2;         // largest distance of the tessellation from the patch, / h
  int max_segments_per_span = 32;  // cap per knot span and direction (a spiked patch needs more)
};

struct PatchIntersection {
  PatchId a;  // a <= b; a == b: the patch meets itself
  PatchId b;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // where they meet (on the tessellation)
  int triangle_pairs = 0;  // intersecting triangle pairs, a measure of the extent
};

struct SelfIntersections {
  std::vector<PatchIntersection> pairs;  // sorted by (a, b)
  long long triangles = 0;               // in the tessellation tested
  // Patches whose tessellation hit max_segments_per_span: coarser than tolerance somewhere, so
  // crossings shallower than its error may be missed there.
  std::vector<PatchId> coarse_patches;
};

// The same result for any number of threads. Throws InputError for a tolerance that is not
// positive and finite, max_segments_per_span < 1, or a patch without control points.
SelfIntersections find_self_intersections(const PatchSet& patches,
                                          const SelfIntersectionOptions& options = {});

}  // namespace meshspline
