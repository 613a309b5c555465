#include "biquartic/biquartic_build.hpp"

#include <algorithm>
#include <string>

#include "meshspline/error.hpp"

namespace meshspline::biquartic {

void require_quads(const PolyMesh& mesh, const char* method) {
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const std::size_t degree = mesh.degree(FaceId(f));
    if (degree != 4)
      throw InputError("face " + std::to_string(f) + " (counted from 0) has " +
                       std::to_string(degree) +
                       " corners: n-gon faces need quadrangulation: not yet supported by "
                       "--method " +
                       method);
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

BiquarticBuild build_biquartic(const PolyMesh& mesh,
                               std::span<const Eigen::Vector3d> vertex_normals) {
  require_quads(mesh, "biquartic");
  BiquarticBuild build;
  build.net = build_curve_net(mesh, vertex_normals);
  build.patches = quad_patch_layout(mesh, "biquartic");
  for (std::size_t f = 0; f < mesh.num_faces(); ++f) {
    const BiquarticPatch patch =
        hermite_patch(face_boundary(mesh, build.net, FaceId(f)), PatchKind::kBiquartic);
    build.patches.patches[f].surface = spline::to_bspline(patch.surface);
    build.max_g1_residual = std::max(build.max_g1_residual, patch.g1_residual);
    build.min_rank = std::min(build.min_rank, patch.rank);
  }
  return build;
}

}  // namespace meshspline::biquartic
