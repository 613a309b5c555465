#pragma once
// The G2 (and G1) Coons construction of seed 000 on a closed quad mesh, in three stages:
//   vertices: frame (Sec. 4), jets (Eq. 11-12), G2 adjustment (Sec. 3.6), end conditions of
//             Sec. 6.1-6.4;
//   edges:    proposals for the higher end derivatives from both ends, then per vertex the
//             compatibility systems of Sec. 6.5-6.6;
//   faces:    the curves of each side (Sec. 6.7) and one Coons patch per quad.
// The first two stages give CoonsEdgeData, from which each patch is a pure function
// (coons_face), so the patches can be made all at once (build_coons) or one at a time
// (CoonsPatchSource). The compatibility systems and the faces run in parallel (oneTBB); every
// index writes only its own result, so the output is the same for any thread count.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "coons/edge_curves.hpp"
#include "coons/edge_end_conditions.hpp"
#include "coons/quad_mesh.hpp"
#include "coons/second_cross_fairing.hpp"
#include "coons/vertex_frame.hpp"
#include "meshspline/coons.hpp"
#include "meshspline/patch_set.hpp"

namespace meshspline::coons {

struct CoonsOptions {
  CoonsMethod method = CoonsMethod::g2;
  TangentOptions tangents;
  // g2: the free tangential parts of Sec. 6.6 at the fairest (second_cross_fairing.hpp, a pass
  // over the faces at the end of the edges stage), else the paper's least change of proposals.
  bool fair_second_cross = false;
  // The patches' inner control points at the fairest for their outer bands
  // (spline/interior_fairing.hpp) on the faces where that bends less, else the Coons patches'.
  bool fair_interior = true;
};

// PatchSet::method of the result: "g2" or "g1".
std::string method_name(CoonsMethod method);

// What the faces stage needs besides the quad mesh: the end conditions of every halfedge after
// the compatibility systems of Sec. 6.5-6.6 (680 bytes per halfedge).
struct CoonsEdgeData {
  CoonsMethod method = CoonsMethod::g2;
  std::vector<int> outgoing;               // per halfedge: outgoing_index of the quad mesh
  std::vector<std::vector<EdgeEnd>> ends;  // per vertex, per outgoing halfedge
  // Per face: 1 where coons_face fairs the patch's interior (CoonsOptions::fair_interior).
  std::vector<std::uint8_t> faired_interior;
  // Largest residual the compatibility systems of Sec. 6.5-6.6 leave at a vertex (g2).
  double max_compatibility_residual = 0;
  CoonsStageSeconds seconds;      // vertices and edges, wall clock (quadrangulation left 0)
  CoonsStageSeconds cpu_seconds;  // the same in CPU time of the process (all threads)

  const EdgeEnd& end(const PolyMesh& mesh, HalfedgeId h) const {
    return ends[mesh.tail(h).index()][outgoing[h.index()]];
  }
};

// The vertices and edges stages. Throws InputError naming the vertex where a frame cannot be
// built (T-corner, fold).
CoonsEdgeData coons_edge_data(const QuadMesh& quads, const CoonsOptions& options = {});

// The end conditions of face f's sides (g2).
FaceEnds face_ends(const PolyMesh& mesh, const CoonsEdgeData& edges, FaceId f);

struct CoonsFace {
  Patch patch;  // provenance from the QuadMesh
  // Per corner, in PatchSide corner order: the largest distance between the corner partials
  // (orders up to 2 in u and in v) that its two sides imply (spline::coons_corner_mismatches).
  // Zero (up to rounding) means the patch reproduces its data.
  std::array<double, 4> corner_mismatch{};
};

// The faces stage for face f: its four sides (Sec. 6.7) and the Coons patch. Pure; safe to
// call from several threads at once.
CoonsFace coons_face(const QuadMesh& quads, const CoonsEdgeData& edges, FaceId f);

// The largest corner mismatch and degrees over faces.
struct CoonsFacesSummary {
  double max_corner_mismatch = 0;  // over every CoonsFace::corner_mismatch
  int degree_u = 0;
  int degree_v = 0;
};

// The faces stage in bounded memory: every patch made (in parallel) and dropped.
CoonsFacesSummary summarize_faces(const QuadMesh& quads, const CoonsEdgeData& edges);

// The patch boundaries shared by the faces of each edge (patch k's side j is the halfedge j of
// face k's face_halfedges), in edge order.
std::vector<PatchAdjacency> coons_adjacency(const PolyMesh& mesh);

struct CoonsBuild {
  PatchSet patches;  // one per quad, in face order; provenance from the QuadMesh
  std::vector<std::array<double, 4>> corner_mismatch;  // per patch: CoonsFace::corner_mismatch
  CoonsFacesSummary faces;
  double max_compatibility_residual = 0;  // CoonsEdgeData's
  CoonsStageSeconds seconds;              // vertices, edges and faces (as CoonsEdgeData's)
  CoonsStageSeconds cpu_seconds;
};

// All three stages, every patch held. Throws as coons_edge_data.
CoonsBuild build_coons(const QuadMesh& quads, const CoonsOptions& options = {});

}  // namespace meshspline::coons
