#include "biquartic/biquartic_build.hpp"

#include <algorithm>
#include <string>

#include "biquartic/bicubic_build.hpp"
#include "coons/quadrangulation.hpp"
#include "meshspline/error.hpp"

namespace meshspline::biquartic {

void require_quads(const PolyMesh& mesh, const char* method) {
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const std::size_t degree = mesh.degree(FaceId(f));
    if (degree != 4)
      throw InputError("face " + std::to_string(f) + " (counted from 0) has " +
                       std::to_string(degree) + " corners: --method " + method +
                       " quadrangulates n-gon faces of closed meshes only");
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
      patch.corners[k] = mesh.source_vertex(mesh.tail(h[k]));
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
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const BiquarticPatch patch = hermite_patch(face_boundary(mesh, build.net, FaceId(f)), kind);
    build.patches.patches[f].surface = spline::to_bspline(patch.surface);
    build.max_g1_residual = std::max(build.max_g1_residual, patch.g1_residual);
    build.min_rank = std::min(build.min_rank, patch.rank);
  }
}

BiquarticBuild build_biquartic(const PolyMesh& mesh,
                               std::span<const Eigen::Vector3d> vertex_normals) {
  require_quads(mesh, "biquartic");
  BiquarticBuild build;
  build.net = build_curve_net(mesh, vertex_normals);
  add_patches(mesh, PatchKind::kBiquartic, build);
  return build;
}

BiquarticBuild build_on_polygons(const PolyMesh& mesh,
                                 std::span<const Eigen::Vector3d> vertex_normals, PatchKind kind) {
  const auto build = [kind](const PolyMesh& quads, std::span<const Eigen::Vector3d> normals) {
    return kind == PatchKind::kBiquartic ? build_biquartic(quads, normals)
                                         : build_bicubic(quads, normals);
  };
  bool all_quads = true;
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) all_quads &= mesh.degree(FaceId(f)) == 4;
  if (all_quads || !mesh.is_closed()) return build(mesh, vertex_normals);
  const coons::QuadMesh quads = coons::quadrangulate(mesh);
  std::vector<Eigen::Vector3d> normals;
  for (const auto& n : quads.normals) normals.push_back(n.value_or(Eigen::Vector3d::Zero()));
  BiquarticBuild result = build(quads.mesh, normals);
  for (Patch& patch : result.patches.patches) {
    const std::size_t f = patch.face.index();
    patch.face = quads.source_face[f];
    for (VertexId& v : patch.corners) {
      const VertexId source = quads.source_vertex[v.index()];
      v = source.valid() ? mesh.source_vertex(source) : VertexId();
    }
    for (EdgeId& e : patch.edges) e = quads.source_edge[e.index()];
  }
  return result;
}

}  // namespace meshspline::biquartic
