#include "coons/coons_build.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <string>
#include <vector>

#include "base/parallel_for_lowest_error.hpp"
#include "coons/edge_end_conditions.hpp"
#include "coons/g2_patch.hpp"
#include "coons/g2_vertex_condition.hpp"
#include "coons/vertex_jets.hpp"
#include "meshspline/error.hpp"
#include "spline/bending_energy.hpp"
#include "spline/coons_patch.hpp"
#include "spline/interior_fairing.hpp"

namespace meshspline::coons {
namespace {

using base::parallel_for_lowest_error;

using Clock = std::chrono::steady_clock;

// Wall clock and CPU time of one stage.
class StageTimer {
 public:
  StageTimer() : wall_(Clock::now()), cpu_(std::clock()) {}
  void stop(double& wall, double& cpu) const {
    wall = std::chrono::duration<double>(Clock::now() - wall_).count();
    cpu = static_cast<double>(std::clock() - cpu_) / CLOCKS_PER_SEC;
  }

 private:
  Clock::time_point wall_;
  std::clock_t cpu_;
};

// Frees the memory of a vector (clear() keeps its capacity).
template <class T>
void release(std::vector<T>& items) {
  std::vector<T>().swap(items);
}

// The summary of one face.
CoonsFacesSummary summary_of(const CoonsFace& face) {
  CoonsFacesSummary summary;
  for (const double m : face.corner_mismatch)
    summary.max_corner_mismatch = std::max(summary.max_corner_mismatch, m);
  summary.degree_u = face.patch.surface.degree_u();
  summary.degree_v = face.patch.surface.degree_v();
  return summary;
}

CoonsFacesSummary largest(const std::vector<CoonsFacesSummary>& faces) {
  CoonsFacesSummary summary;
  for (const CoonsFacesSummary& face : faces) {
    summary.max_corner_mismatch = std::max(summary.max_corner_mismatch, face.max_corner_mismatch);
    summary.degree_u = std::max(summary.degree_u, face.degree_u);
    summary.degree_v = std::max(summary.degree_v, face.degree_v);
  }
  return summary;
}

// The faces' free Sec. 6.6 tangential unknowns at the fairest (second_cross_fairing.hpp),
// written into the ends: at corner k of a face, c'' and d'' of the side leaving it and a'' and
// b'' of the side arriving belong to that face alone. All faces are solved from the ends as
// Sec. 6.6 leaves them, then written.
void fair_second_cross(const PolyMesh& mesh, CoonsEdgeData& data) {
  const std::size_t nf = mesh.num_faces();
  std::vector<std::array<double, 16>> chosen(nf);
  parallel_for_lowest_error(nf, [&](std::size_t f) {
    const FaceEnds fair = fairest_face_ends(face_ends(mesh, data, FaceId(f)));
    for (int k = 0; k < 4; ++k) {
      const EdgeEnd& leaving = fair.tails[k];
      const EdgeEnd& arriving = fair.heads[(k + 3) % 4];
      chosen[f][4 * k] = leaving.c[2];
      chosen[f][4 * k + 1] = leaving.d[2];
      chosen[f][4 * k + 2] = arriving.a[2];
      chosen[f][4 * k + 3] = arriving.b[2];
    }
  });
  const auto end = [&](HalfedgeId h) -> EdgeEnd& {
    return data.ends[mesh.tail(h).index()][data.outgoing[h.index()]];
  };
  for (std::size_t f = 0; f < nf; ++f) {
    const std::vector<HalfedgeId> halfedges = mesh.face_halfedges(FaceId(f));
    for (int k = 0; k < 4; ++k) {
      EdgeEnd& leaving = end(halfedges[k]);
      EdgeEnd& arriving = end(mesh.opposite(halfedges[(k + 3) % 4]));
      leaving.c[2] = chosen[f][4 * k];
      leaving.d[2] = chosen[f][4 * k + 1];
      arriving.a[2] = chosen[f][4 * k + 2];
      arriving.b[2] = chosen[f][4 * k + 3];
    }
  }
}

// The rows at each side of a patch that its continuity conditions fix: position and cross
// derivatives up to order 2 (g2) or 1 (g1).
int interior_band(CoonsMethod method) {
  return method == CoonsMethod::g2 ? 3 : 2;
}

// The faces whose patches bend at least 1 % less (k1^2 + k2^2 dA, 6 Gauss nodes per knot span)
// with the interior faired than as the Coons Boolean sum fills it. The margin keeps the choice
// from turning on rounding where both bend alike (a torus moved 1e6 from the origin).
constexpr double kFairerBy = 0.99;

std::vector<std::uint8_t> faces_to_fair(const QuadMesh& quads, const CoonsEdgeData& edges) {
  std::vector<std::uint8_t> fair(quads.mesh.num_faces(), 0);
  parallel_for_lowest_error(fair.size(), [&](std::size_t f) {
    const BSplineSurface coons = coons_face(quads, edges, FaceId(f)).patch.surface;
    const BSplineSurface faired = spline::faired_interior(coons, interior_band(edges.method));
    fair[f] = spline::bending_energy(faired, 6) < kFairerBy * spline::bending_energy(coons, 6);
  });
  return fair;
}

// PatchSide corner index of the corner (u, v) in {0, 1}^2.
int side_corner(int u, int v) {
  return v == 0 ? u : 3 - u;
}

}  // namespace

std::string method_name(CoonsMethod method) {
  return method == CoonsMethod::g2 ? "g2" : "g1";
}

CoonsEdgeData coons_edge_data(const QuadMesh& quads, const CoonsOptions& options) {
  const PolyMesh& mesh = quads.mesh;
  const std::size_t nv = mesh.num_vertices();
  std::vector<VertexStar> stars = vertex_stars(quads);
  CoonsEdgeData data;
  data.method = options.method;
  data.outgoing = outgoing_index(mesh);
  const std::vector<int>& index = data.outgoing;

  // Vertices: N and V_i (Sec. 4), C_ii and C_ij (Eq. 11-12, which need the tangents of the
  // neighbours), the G2 adjustment (Sec. 3.6) and the end conditions of Sec. 6.1-6.4.
  auto timer = StageTimer();
  std::vector<VertexFrame> frames(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    try {
      frames[v] = vertex_frame(stars[v], options.tangents);
    } catch (const InputError& e) {
      throw InputError(describe_quad_vertex(quads, VertexId(v)) + ": " + e.what());
    }
  }
  const auto tangent = [&](HalfedgeId h) -> const Eigen::Vector3d& {
    return frames[mesh.tail(h).index()].tangents[index[h.index()]];
  };
  std::vector<VertexJets> jets(nv);
  std::vector<std::vector<EdgeEnd>>& ends = data.ends;
  ends.resize(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    std::vector<SectorNeighbourTangents> sectors;
    for (const HalfedgeId h : mesh.outgoing(VertexId(v))) {
      // Sector face (v, v_i, d_i, v_j): hat V_j at v_i towards d_i, hat V_i at v_j towards d_i.
      sectors.push_back({tangent(mesh.opposite(mesh.prev(mesh.prev(h)))), tangent(mesh.next(h))});
    }
    jets[v] = adjust_to_g2(estimate_vertex_jets(stars[v], frames[v], sectors));
    ends[v] = first_order_end_conditions(jets[v]);
    for (EdgeEnd& end : ends[v]) end.a[2] = end.b[2] = end.c[2] = end.d[2] = 0.0;
  }
  // Only the jets and the end conditions are used from here on.
  release(stars);
  release(frames);
  timer.stop(data.seconds.vertices, data.cpu_seconds.vertices);

  // Edges: the higher end derivatives proposed from both ends (the normal part of I''' from the
  // vertex alone), then made compatible per vertex (Sec. 6.5-6.6).
  timer = StageTimer();
  const auto end_of = [&](HalfedgeId h) -> EdgeEnd& {
    return ends[mesh.tail(h).index()][index[h.index()]];
  };
  for (std::size_t e = 0; e < mesh.num_edges(); ++e) {
    const HalfedgeId h = mesh.halfedge(EdgeId(e));
    propose_edge_derivatives(end_of(h), end_of(mesh.opposite(h)));
  }
  for (std::size_t h = 0; h < mesh.num_halfedges(); ++h) {
    propose_left_scalar_derivatives(end_of(HalfedgeId(h)), end_of(mesh.opposite(HalfedgeId(h))));
  }
  std::vector<double> residual(nv);
  parallel_for_lowest_error(nv, [&](std::size_t v) {
    propose_spanning_third_derivatives(jets[v], ends[v]);
    CompatibilitySolution solution = twist_compatibility(jets[v], std::move(ends[v]));
    ends[v] = std::move(solution.ends);
    residual[v] = solution.residual;
  });
  for (const double r : residual) {
    data.max_compatibility_residual = std::max(data.max_compatibility_residual, r);
  }
  if (options.method == CoonsMethod::g2 && options.fair_second_cross) fair_second_cross(mesh, data);
  if (options.fair_interior) data.faired_interior = faces_to_fair(quads, data);
  timer.stop(data.seconds.edges, data.cpu_seconds.edges);
  return data;
}

FaceEnds face_ends(const PolyMesh& mesh, const CoonsEdgeData& edges, FaceId f) {
  const std::vector<HalfedgeId> halfedges = mesh.face_halfedges(f);
  FaceEnds ends;
  for (int k = 0; k < 4; ++k) {
    ends.tails[k] = edges.end(mesh, halfedges[k]);
    ends.heads[k] = edges.end(mesh, mesh.opposite(halfedges[k]));
  }
  return ends;
}

CoonsFace coons_face(const QuadMesh& quads, const CoonsEdgeData& edges, FaceId f) {
  const PolyMesh& mesh = quads.mesh;
  const std::vector<HalfedgeId> halfedges = mesh.face_halfedges(f);
  CoonsFace face;
  face.patch.face = quads.source_face[f.index()];
  if (!quads.source_corners.empty()) face.patch.face_corners = quads.source_corners[f.index()];
  for (int k = 0; k < 4; ++k) {
    const HalfedgeId h = halfedges[k];
    face.patch.corners[k] = quads.source_vertex[mesh.tail(h).index()];
    face.patch.edges[k] = quads.source_edge[mesh.edge(h).index()];
  }
  if (edges.method == CoonsMethod::g2) {
    G2Patch g2 = g2_face_patch(face_ends(mesh, edges, f));
    for (int corner = 0; corner < spline::kCoonsCornerCount; ++corner)
      face.corner_mismatch[side_corner(corner % 2, corner / 2)] = g2.corner_mismatch[corner];
    face.patch.surface = std::move(g2.surface);
  } else {
    std::array<spline::CoonsCcwSide, 4> sides;
    for (int k = 0; k < 4; ++k) {
      const HalfedgeId h = halfedges[k];
      sides[k] = g1_left_side(edges.end(mesh, h), edges.end(mesh, mesh.opposite(h)));
    }
    const spline::CoonsBoundaryData data =
        g1_second_cross_derivatives(spline::coons_data_from_ccw_sides(sides));
    for (const spline::CoonsCornerMismatch& m : spline::coons_corner_mismatches(data)) {
      double& worst = face.corner_mismatch[side_corner(m.corner_u, m.corner_v)];
      worst = std::max(worst, m.distance());
    }
    face.patch.surface = spline::coons_patch(data);
  }
  if (!edges.faired_interior.empty() && edges.faired_interior[f.index()]) {
    face.patch.surface =
        spline::faired_interior(std::move(face.patch.surface), interior_band(edges.method));
  }
  return face;
}

std::vector<PatchAdjacency> coons_adjacency(const PolyMesh& mesh) {
  std::vector<int> side_of(mesh.num_halfedges(), -1);
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const std::vector<HalfedgeId> halfedges = mesh.face_halfedges(FaceId(f));
    for (std::size_t k = 0; k < halfedges.size(); ++k)
      side_of[halfedges[k].index()] = static_cast<int>(k);
  }
  std::vector<PatchAdjacency> adjacency;
  adjacency.reserve(mesh.num_edges());
  for (std::size_t e = 0; e < mesh.num_edges(); ++e) {
    const HalfedgeId h = mesh.halfedge(EdgeId(e));
    const HalfedgeId o = mesh.opposite(h);
    adjacency.push_back(
        {{PatchId(mesh.face(h).index()), static_cast<PatchSide>(side_of[h.index()])},
         {PatchId(mesh.face(o).index()), static_cast<PatchSide>(side_of[o.index()])}});
  }
  return adjacency;
}

CoonsFacesSummary summarize_faces(const QuadMesh& quads, const CoonsEdgeData& edges) {
  std::vector<CoonsFacesSummary> faces(quads.mesh.num_faces());
  parallel_for_lowest_error(faces.size(), [&](std::size_t f) {
    faces[f] = summary_of(coons_face(quads, edges, FaceId(f)));
  });
  return largest(faces);
}

CoonsBuild build_coons(const QuadMesh& quads, const CoonsOptions& options) {
  CoonsBuild build;
  const CoonsEdgeData edges = coons_edge_data(quads, options);
  build.max_compatibility_residual = edges.max_compatibility_residual;
  build.seconds = edges.seconds;
  build.cpu_seconds = edges.cpu_seconds;

  // Faces: each writes only its own patch and mismatches.
  const auto timer = StageTimer();
  build.patches.method = method_name(options.method);
  const std::size_t nf = quads.mesh.num_faces();
  build.patches.patches.resize(nf);
  build.corner_mismatch.resize(nf);
  std::vector<CoonsFacesSummary> faces(nf);
  parallel_for_lowest_error(nf, [&](std::size_t f) {
    CoonsFace face = coons_face(quads, edges, FaceId(f));
    faces[f] = summary_of(face);
    build.corner_mismatch[f] = face.corner_mismatch;
    build.patches.patches[f] = std::move(face.patch);
  });
  build.faces = largest(faces);
  build.patches.adjacency = coons_adjacency(quads.mesh);
  timer.stop(build.seconds.faces, build.cpu_seconds.faces);
  return build;
}

}  // namespace meshspline::coons
