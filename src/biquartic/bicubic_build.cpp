#include "biquartic/bicubic_build.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "base/decimal.hpp"
#include "base/parallel_for_lowest_error.hpp"
#include "biquartic/bicubic_curve.hpp"
#include "meshspline/error.hpp"

namespace meshspline::biquartic {
namespace {

// Conditions met to this (relative) count as met; the degenerate case leaves O(1).
constexpr double kCurveTolerance = 1e-9;

}  // namespace

BiquarticBuild build_bicubic(const PolyMesh& mesh,
                             std::span<const Eigen::Vector3d> vertex_normals) {
  require_quads(mesh, "bicubic");
  BiquarticBuild build;
  build.net.edges.resize(mesh.num_edges());
  build.net.vertex_residual.assign(mesh.num_vertices(), 0.0);
  std::vector<double> residual(mesh.num_edges());
  base::parallel_for_lowest_error(mesh.num_edges(), [&](std::size_t e) {
    const HalfedgeId h = mesh.halfedge(EdgeId(e));
    const VertexId a = mesh.tail(h);
    const VertexId b = mesh.head(h);
    const Eigen::Vector3d& na = vertex_normals[a.index()];
    const Eigen::Vector3d& nb = vertex_normals[b.index()];
    const BicubicCurveFit fit = bicubic_edge_curve(mesh.position(a), na, mesh.position(b), nb);
    if (!(fit.residual <= kCurveTolerance))
      throw InputError(
          "edge " + std::to_string(e) + " (vertices " + std::to_string(a.index()) + " and " +
          std::to_string(b.index()) +
          ", counted from 0): the normals at its ends are parallel but not orthogonal to it, so "
          "no cubic curve has the linear normal field of --method bicubic (Xue, Demkowicz and "
          "Rachowicz Sec. 4.2; "
          "condition residual " +
          base::decimal(fit.residual) + "); use --method biquartic");
    build.net.edges[e] = {fit.curve, {na, nb, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}};
    residual[e] = fit.residual;
  });
  for (const double r : residual)
    build.net.max_orthogonality_residual = std::max(build.net.max_orthogonality_residual, r);
  add_patches(mesh, PatchKind::kBicubic, build);
  return build;
}

}  // namespace meshspline::biquartic
