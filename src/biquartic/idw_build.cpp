#include "biquartic/idw_build.hpp"

#include <algorithm>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "base/parallel_for_lowest_error.hpp"
#include "biquartic/biquartic_build.hpp"
#include "mesh/bounding_box.hpp"
#include "meshspline/error.hpp"
#include "spline/moved_patches.hpp"

namespace meshspline::biquartic {

namespace {

// Below this the projected normal of Eq. 4.60 is too close to undefined to trust.
constexpr double kSmallestEdgeDefect = 1e-8;

IdwEdge oriented(const std::vector<IdwEdge>& net, const PolyMesh& mesh, HalfedgeId h) {
  const IdwEdge& e = net[mesh.edge(h).index()];
  return h == mesh.halfedge(mesh.edge(h)) ? e : reversed(e);
}

}  // namespace

std::vector<IdwEdge> idw_curve_net(const PolyMesh& mesh,
                                   std::span<const Eigen::Vector3d> vertex_normals) {
  std::vector<IdwEdge> net(mesh.num_edges());
  for (std::size_t e = 0; e < mesh.num_edges(); ++e) {
    const HalfedgeId h = mesh.halfedge(EdgeId(e));
    const VertexId a = mesh.tail(h), b = mesh.head(h);
    const Eigen::Vector3d &na = vertex_normals[a.index()], &nb = vertex_normals[b.index()];
    net[e] = {edge_curve(mesh.position(a), na, mesh.position(b), nb), na, nb};
    const std::string name = "edge " + std::to_string(e) + " (vertices " +
                             std::to_string(a.index()) + " and " + std::to_string(b.index()) +
                             ", counted from 0)";
    if (net[e].curve.t0.isZero() || net[e].curve.t1.isZero())
      throw InputError(name + " is parallel to the normal at one of its ends (Eq. 4.58)");
    if (idw_edge_defect(net[e]) < kSmallestEdgeDefect)
      throw InputError(name + ": the linear combination of its end normals becomes parallel " +
                       "to the curve, so there is no IDW edge normal (Eq. 4.60)");
  }
  return net;
}

IdwSides idw_face_sides(const PolyMesh& mesh, const std::vector<IdwEdge>& net, FaceId f) {
  const std::vector<HalfedgeId> h = mesh.face_halfedges(f);
  return {oriented(net, mesh, h[0]), oriented(net, mesh, h[1]), reversed(oriented(net, mesh, h[2])),
          reversed(oriented(net, mesh, h[3]))};
}

IdwBuild build_idw(const PolyMesh& mesh, std::span<const Eigen::Vector3d> vertex_normals,
                   const IdwFitOptions& fit) {
  for (std::size_t f = 0; f < mesh.num_faces(); ++f)
    if (mesh.degree(FaceId(f)) != 4)
      throw InputError("face " + std::to_string(f) + " (counted from 0) has " +
                       std::to_string(mesh.degree(FaceId(f))) +
                       " corners: --method idw needs a quad mesh");
  require_normals_facing_faces(mesh, vertex_normals, input_mesh_names(mesh));
  IdwBuild build;
  build.origin = mesh::local_origin(mesh.positions());
  const PolyMesh local = mesh.moved(-build.origin);
  build.net = idw_curve_net(local, vertex_normals);
  build.patches = quad_patch_layout(local, "idw");
  for (std::size_t f = 0; f < local.num_faces(); ++f)
    build.exact.emplace_back(idw_face_sides(local, build.net, FaceId(f)));
  build.fits.resize(mesh.num_faces());
  std::vector<std::optional<PatchFold>> folds(mesh.num_faces());
  base::parallel_for_lowest_error(mesh.num_faces(), [&](std::size_t f) {
    folds[f] = find_idw_fold(build.exact[f]);
    build.fits[f] = fit_idw_patch(build.exact[f], fit);
    build.patches.patches[f].surface = build.fits[f].surface;
  });
  for (std::size_t f = 0; f < folds.size(); ++f)
    if (folds[f]) build.folds.push_back({PatchId(f), folds[f]->u, folds[f]->v, folds[f]->cosine});
  spline::move_patches(build.patches, build.origin);
  return build;
}

std::string describe_folds(const IdwBuild& build) {
  if (build.folds.empty()) return {};
  return describe_folds(build.patches, build.folds, 0) +
         ". IDW folds near patch corners sharper than about 37 degrees and inside sliver quads, "
         "whose edge functions reach past the opposite side (docs/idw.md)";
}

IdwFitSummary summarize_fits(std::span<const IdwFit> fits) {
  if (fits.empty()) return {};
  IdwFitSummary summary{fits.front().spans, fits.front().spans, 0};
  for (const IdwFit& fit : fits) {
    summary.fewest_spans = std::min(summary.fewest_spans, fit.spans);
    summary.most_spans = std::max(summary.most_spans, fit.spans);
    summary.largest_error = std::max(summary.largest_error, fit.error);
  }
  return summary;
}

SurfaceJet idw_surface_jet(const IdwBuild& build, std::size_t index, double u, double v) {
  constexpr double kStep = 1e-6;
  const IdwPatch& patch = build.exact[index];
  const IdwJet j = patch.jet(u, v);
  const auto step = [](double t) {
    return std::pair{std::max(0.0, t - kStep), std::min(1.0, t + kStep)};
  };
  const auto [u0, u1] = step(u);
  const auto [v0, v1] = step(v);
  const IdwJet a = patch.jet(u0, v), b = patch.jet(u1, v), c = patch.jet(u, v0),
               d = patch.jet(u, v1);
  SurfaceJet jet;
  jet.point = j.point + build.origin;
  jet.su = j.su;
  jet.sv = j.sv;
  jet.suu = (b.su - a.su) / (u1 - u0);
  jet.svv = (d.sv - c.sv) / (v1 - v0);
  jet.suv = 0.5 * ((b.sv - a.sv) / (u1 - u0) + (d.su - c.su) / (v1 - v0));
  return jet;
}

}  // namespace meshspline::biquartic
