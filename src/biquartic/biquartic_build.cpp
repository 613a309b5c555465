#include "biquartic/biquartic_build.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>

#include "base/decimal.hpp"
#include "base/parallel_for_lowest_error.hpp"
#include "biquartic/bicubic_build.hpp"
#include "coons/quadrangulation.hpp"
#include "mesh/vector_area.hpp"
#include "meshspline/error.hpp"

namespace meshspline::biquartic {

void require_quads(const PolyMesh& mesh, const char* method) {
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const std::size_t degree = mesh.degree(FaceId(f));
    if (degree != 4)
      throw InputError("face " + std::to_string(f) + " (counted from 0) has " +
                       std::to_string(degree) + " corners: " + method +
                       " patches need quads (build_on_polygons quadrangulates other faces first)");
  }
}

MeshElementNames input_mesh_names(const PolyMesh& mesh) {
  return {[&mesh](VertexId v) {
            return "vertex " + std::to_string(mesh.source_vertex(v).index()) + " (counted from 0)";
          },
          [](FaceId f) { return "face " + std::to_string(f.index()) + " (counted from 0)"; },
          "flipped or inconsistent normals in the file; where it gives none, the faces at the "
          "vertex fold over so that no direction is within 90 degrees of all of theirs"};
}

void require_normals_facing_faces(const PolyMesh& mesh,
                                  std::span<const Eigen::Vector3d> vertex_normals,
                                  const MeshElementNames& names) {
  if (vertex_normals.size() != mesh.num_vertices())
    throw InputError(std::to_string(vertex_normals.size()) + " vertex normals for " +
                     std::to_string(mesh.num_vertices()) + " vertices");
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const std::vector<HalfedgeId> hs = mesh.face_halfedges(FaceId(f));
    const Eigen::Vector3d area = mesh::vector_area(mesh, FaceId(f));
    double perimeter = 0;
    for (const HalfedgeId h : hs)
      perimeter += (mesh.position(mesh.head(h)) - mesh.position(mesh.tail(h))).norm();
    if (!(area.norm() > 1e-14 * perimeter * perimeter))
      throw InputError(names.face(FaceId(f)) + " is degenerate: it has no area");
    for (const HalfedgeId h : hs) {
      const VertexId v = mesh.tail(h);
      const Eigen::Vector3d& n = vertex_normals[v.index()];
      if (n.isZero())
        throw InputError(names.vertex(v) +
                         " has no normal: the file gives none and its one-ring has no area to "
                         "estimate one from");
      if (n.dot(area) >= 0) continue;
      const double degrees =
          std::acos(std::clamp(n.dot(area.normalized()), -1.0, 1.0)) * 180 / std::numbers::pi;
      throw InputError("the normal at " + names.vertex(v) + " is " + base::decimal(degrees) +
                       " degrees from " + names.face(FaceId(f)) +
                       ", which it touches: more than 90 degrees, so no surface through the "
                       "vertex can have that normal and contain the face's side of it (" +
                       names.facing_away_cause + ")");
    }
  }
}

PatchBoundaryCurves face_boundary(const PolyMesh& mesh, const CurveNet& net, FaceId f) {
  const std::vector<HalfedgeId> h = mesh.face_halfedges(f);
  auto side = [&](int k, bool backwards) {
    const EdgeNet e = oriented(net, mesh, h[k]);
    return backwards ? BoundaryCurve{reversed(e.curve), reversed(e.normal)}
                     : BoundaryCurve{e.curve, e.normal};
  };
  return {side(0, false), side(1, false), side(2, true), side(3, true)};
}

PatchSet quad_patch_layout(const PolyMesh& mesh, std::string method) {
  PatchSet set;
  set.method = std::move(method);
  set.patches.resize(mesh.num_faces());
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    Patch& patch = set.patches[f];
    patch.face = FaceId(f);
    const std::vector<HalfedgeId> h = mesh.face_halfedges(FaceId(f));
    for (int k = 0; k < 4; ++k) {
      patch.corners[k] = mesh.tail(h[k]);
      patch.edges[k] = mesh.edge(h[k]);
    }
  }
  for (std::size_t e = 0; e < mesh.num_edges(); ++e) {
    const HalfedgeId h = mesh.halfedge(EdgeId(e));
    if (mesh.is_boundary(h) || mesh.is_boundary(mesh.opposite(h))) continue;
    auto boundary = [&](HalfedgeId side) {
      const FaceId f = mesh.face(side);
      const std::vector<HalfedgeId> hs = mesh.face_halfedges(f);
      const auto k = std::find(hs.begin(), hs.end(), side) - hs.begin();
      return PatchBoundary{PatchId(f.index()), static_cast<PatchSide>(k)};
    };
    set.adjacency.push_back({boundary(h), boundary(mesh.opposite(h))});
  }
  return set;
}

void add_patches(const PolyMesh& mesh, PatchKind kind, BiquarticBuild& build) {
  build.patches = quad_patch_layout(mesh, kind == PatchKind::kBiquartic ? "biquartic" : "bicubic");
  struct Checked {
    double g1_residual = 0;
    int rank = 0;
    std::optional<PatchFold> fold;
  };
  std::vector<Checked> checked(mesh.num_faces());
  base::parallel_for_lowest_error(mesh.num_faces(), [&](std::size_t f) {
    const PatchBoundaryCurves sides = face_boundary(mesh, build.net, FaceId(f));
    const BiquarticPatch patch = hermite_patch(sides, kind);
    build.patches.patches[f].surface = spline::to_bspline(patch.surface);
    checked[f] = {patch.g1_residual, patch.rank, find_fold(patch.surface, sides)};
  });
  for (std::size_t f = 0; f < checked.size(); ++f) {
    build.max_g1_residual = std::max(build.max_g1_residual, checked[f].g1_residual);
    build.min_rank = std::min(build.min_rank, checked[f].rank);
    if (const std::optional<PatchFold>& fold = checked[f].fold)
      build.folds.push_back({PatchId(f), fold->u, fold->v, fold->cosine});
  }
}

std::string describe_folds(const PatchSet& patches, std::span<const BiquarticFold> folds,
                           std::size_t overturned_edges) {
  if (folds.empty()) return {};
  constexpr std::size_t kListed = 3;
  const auto name = [](auto id) { return id.valid() ? std::to_string(id.index()) : "added"; };
  std::ostringstream text;
  text << folds.size() << " of " << patches.patches.size()
       << " patches fold (their normal turns against the prescribed normals): ";
  for (std::size_t k = 0; k < std::min(kListed, folds.size()); ++k) {
    const BiquarticFold& fold = folds[k];
    const Patch& patch = patches.patches[fold.patch.index()];
    text << (k > 0 ? "; " : "") << "patch " << fold.patch.index() << " (face " << name(patch.face)
         << ", corners at vertices";
    for (const VertexId v : patch.corners) text << ' ' << name(v);
    text << ", counted from 0) at (u, v) = (" << fold.u << ", " << fold.v << ")";
  }
  if (folds.size() > kListed) text << "; and " << folds.size() - kListed << " more";
  if (overturned_edges > 0)
    text << ". The normal field along " << overturned_edges
         << " edges turns over: the patch corners at their ends ask for cross slopes a cubic "
            "normal orthogonal to the edge curve cannot give";
  return text.str();
}

std::string describe_folds(const BiquarticBuild& build) {
  return describe_folds(build.patches, build.folds, build.net.overturned.size());
}

BiquarticBuild build_biquartic(const PolyMesh& mesh,
                               std::span<const Eigen::Vector3d> vertex_normals) {
  require_quads(mesh, "biquartic");
  require_normals_facing_faces(mesh, vertex_normals, input_mesh_names(mesh));
  struct Candidate {
    TangentLength tangent_length;
    bool curvature_conditions;
  };
  constexpr std::array<Candidate, 4> kCandidates = {{{TangentLength::kArc, true},
                                                     {TangentLength::kArc, false},
                                                     {TangentLength::kChord, true},
                                                     {TangentLength::kChord, false}}};
  std::optional<BiquarticBuild> best;
  bool previous_met_curvature = true;
  for (const Candidate& candidate : kCandidates) {
    // a net whose curvature conditions were dropped is the next candidate already
    if (!candidate.curvature_conditions && !previous_met_curvature) continue;
    BiquarticBuild build;
    build.net = build_curve_net(mesh, vertex_normals, candidate.curvature_conditions,
                                candidate.tangent_length);
    previous_met_curvature = build.net.curvature_conditions;
    add_patches(mesh, PatchKind::kBiquartic, build);
    if (!best || build.folds.size() < best->folds.size()) best = std::move(build);
    if (best->folds.empty()) break;
  }
  return std::move(*best);
}

BiquarticBuild build_on_polygons(const PolyMesh& mesh,
                                 std::span<const Eigen::Vector3d> vertex_normals, PatchKind kind,
                                 bool pair_triangles) {
  const auto build = [kind](const PolyMesh& quads, std::span<const Eigen::Vector3d> normals) {
    return kind == PatchKind::kBiquartic ? build_biquartic(quads, normals)
                                         : build_bicubic(quads, normals);
  };
  require_normals_facing_faces(mesh, vertex_normals, input_mesh_names(mesh));
  if (!coons::needs_quadrangulation(mesh, vertex_normals)) return build(mesh, vertex_normals);
  // Sec. 5.1's centres: the fitted ones (the Coons default) make these patches fairer on most
  // meshes with n-gons (hexaSphere kh p99 0.52 -> 0.33) but fold more on slivers
  // (rounded_cube: 120 -> 2076 folded patches, catmark_gregory_test1: 0 -> 2; docs/biquartic.md).
  // The middles on spanning curves of the revolution tangents: the spread ones (the Coons
  // default) fold the saddle of tests/biquartic/biquartic_open_mesh_test.cpp.
  coons::QuadrangulationOptions options;
  options.centre = coons::CentrePoint::paper;
  options.tangents.method = coons::TangentMethod::revolution;
  options.pair_triangles = pair_triangles;
  // The quads of a cut pair, kept, fold these patches (hexaSphere_tri: dev 0.044 -> 14.1, G1 =
  // pi; spot_quadrangulated_tri dev 5 -> 3070; bob_small refused), unlike the Coons ones.
  options.keep_cut_pairs = false;
  const coons::QuadMesh quads = coons::quadrangulate(mesh, vertex_normals, options);
  std::vector<Eigen::Vector3d> normals;
  for (const auto& n : quads.normals) normals.push_back(n.value_or(Eigen::Vector3d::Zero()));
  require_normals_facing_faces(
      quads.mesh, normals,
      {[&quads](VertexId v) { return coons::describe_quad_vertex(quads, v); },
       [&quads](FaceId f) { return coons::describe_quad_face(quads, f); },
       "the quadrangulation's quad folds over at the vertex, as on a thin triangle or a sharply "
       "bent n-gon"});
  BiquarticBuild result = build(quads.mesh, normals);
  for (Patch& patch : result.patches.patches) {
    const std::size_t f = patch.face.index();
    patch.face = quads.source_face[f];
    if (!quads.source_corners.empty()) patch.face_corners = quads.source_corners[f];
    for (VertexId& v : patch.corners) {
      v = quads.source_vertex[v.index()];
    }
    for (EdgeId& e : patch.edges) e = quads.source_edge[e.index()];
  }
  return result;
}

}  // namespace meshspline::biquartic
