#pragma once
// The G2 (and G1) Coons construction of seed 000 on a closed quad mesh, in three stages:
//   vertices: frame (Sec. 4), jets (Eq. 11-12), G2 adjustment (Sec. 3.6), end conditions of
//             Sec. 6.1-6.4;
//   edges:    proposals for the higher end derivatives from both ends, then per vertex the
//             compatibility systems of Sec. 6.5-6.6;
//   faces:    the curves of each side (Sec. 6.7) and one Coons patch per quad.
// The compatibility systems and the faces run in parallel (oneTBB); every index writes only its
// own result, so the output is the same for any thread count.
#include <array>
#include <vector>

#include "coons/edge_curves.hpp"
#include "coons/quad_mesh.hpp"
#include "coons/vertex_frame.hpp"
#include "meshspline/patch_set.hpp"

namespace meshspline::coons {

struct CoonsOptions {
  CoonsMethod method = CoonsMethod::g2;
  TangentOptions tangents;
};

struct CoonsStageTimes {
  double vertices = 0;  // seconds: wall clock, or CPU time of the process (all threads)
  double edges = 0;
  double faces = 0;
};

struct CoonsBuild {
  PatchSet patches;  // one per quad, in face order; provenance from the QuadMesh
  // Per patch corner (4 per patch, PatchSide corner order): the largest distance between the
  // corner partials (orders up to 2 in u and in v) that its two sides imply
  // (spline::coons_corner_mismatches). Zero (up to rounding) means the patch reproduces its data.
  std::vector<std::array<double, 4>> corner_mismatch;
  double max_corner_mismatch = 0;
  // Largest residual the compatibility systems of Sec. 6.5-6.6 leave at a vertex (g2).
  double max_compatibility_residual = 0;
  CoonsStageTimes seconds;
  CoonsStageTimes cpu_seconds;
};

// Throws InputError naming the vertex where a frame cannot be built (T-corner, fold).
CoonsBuild build_coons(const QuadMesh& quads, const CoonsOptions& options = {});

}  // namespace meshspline::coons
