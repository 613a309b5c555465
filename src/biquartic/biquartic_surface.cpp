#include "meshspline/biquartic.hpp"

#include <string>
#include <vector>

#include "biquartic/biquartic_build.hpp"
#include "mesh/bounding_box.hpp"
#include "meshspline/error.hpp"
#include "meshspline/mesh_normals.hpp"
#include "spline/moved_patches.hpp"

namespace meshspline {

BiquarticSurface build_biquartic_surface(const PolyMesh& mesh,
                                         std::span<const Eigen::Vector3d> vertex_normals,
                                         BiquarticKind kind, Triangles triangles) {
  if (vertex_normals.size() != mesh.num_vertices())
    throw InputError("biquartic: " + std::to_string(vertex_normals.size()) +
                     " vertex normals for a mesh of " + std::to_string(mesh.num_vertices()) +
                     " vertices");
  // built on the mesh moved to its local origin (moved_patches.hpp)
  const Eigen::Vector3d origin = mesh::local_origin(mesh.positions());
  biquartic::BiquarticBuild built = biquartic::build_on_polygons(
      mesh.moved(-origin), vertex_normals,
      kind == BiquarticKind::kBicubic ? biquartic::PatchKind::kBicubic
                                      : biquartic::PatchKind::kBiquartic,
      triangles == Triangles::kPaired);
  spline::move_patches(built.patches, origin);
  return {std::move(built.patches),
          built.max_g1_residual,
          built.min_rank,
          std::move(built.folds),
          static_cast<int>(built.net.overturned.size()),
          {built.net.tangent_length == biquartic::TangentLength::kChord,
           built.net.curvature_conditions},
          {}};
}

BiquarticSurface build_biquartic_surface(const PolyMesh& mesh, const BiquarticOptions& options) {
  VertexNormals normals = vertex_normals(mesh, options.normals);
  BiquarticSurface surface =
      build_biquartic_surface(mesh, normals.normals, options.kind, options.triangles);
  surface.replaced_normals = std::move(normals.replaced);
  return surface;
}

std::string describe_folds(const BiquarticSurface& surface) {
  return biquartic::describe_folds(surface.patches, surface.folds,
                                   static_cast<std::size_t>(surface.overturned_edges));
}

std::string describe_net(const BiquarticSurface& surface) {
  std::string text = surface.net.chord_lengths ? "chord" : "arc";
  text += " tangent lengths, ";
  text += surface.net.curvature_conditions ? "odd-valence curvature conditions"
                                           : "no curvature conditions";
  if (surface.folds.empty()) return text + " (the first of the 4 candidate nets without folds)";
  const std::size_t folds = surface.folds.size();
  return text + " (fewest folds: " + std::to_string(folds) + (folds == 1 ? " patch" : " patches") +
         "; every candidate net folds)";
}

}  // namespace meshspline
