#pragma once
// --method idw: seed 001 Sec. 4.1 on a quad mesh, open or closed. Per edge the Eq. 4.58 cubic
// Hermite curve with the projected linear normal (idw_patch.hpp), then one exact IDW patch per
// face, patch corner k at face corner k (as build_biquartic), and its B-spline fit
// (idw_fit.hpp) for the PatchSet.
#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "biquartic/idw_fit.hpp"
#include "biquartic/idw_fold.hpp"
#include "biquartic/idw_patch.hpp"
#include "meshspline/biquartic.hpp"
#include "meshspline/differential_geometry.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/patch_set.hpp"

namespace meshspline::biquartic {

// One IdwEdge per mesh edge e, from tail(2e) to head(2e). Throws InputError naming the edge
// when it is parallel to a normal at one of its ends, or when the linear combination of its
// end normals becomes parallel to the curve (no normal plane to project to).
std::vector<IdwEdge> idw_curve_net(const PolyMesh& mesh,
                                   std::span<const Eigen::Vector3d> vertex_normals);

// The sides of face f's patch (south along the face's halfedge 0, as face_boundary).
IdwSides idw_face_sides(const PolyMesh& mesh, const std::vector<IdwEdge>& net, FaceId f);

struct IdwBuild {
  std::vector<IdwEdge> net;
  std::vector<IdwPatch> exact;  // patch i for face i, on the mesh moved by -origin
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // mesh::local_origin (moved_patches.hpp)
  PatchSet patches;          // their fits, with quad_patch_layout's provenance and adjacency
  std::vector<IdwFit> fits;  // patch i's fit figures
  // Exact patches that fold (find_idw_fold), in patch order; describe_folds words a warning.
  std::vector<BiquarticFold> folds;
};

// vertex_normals: unit, one per mesh vertex. Throws InputError naming the face when a face is
// not a quad, and the errors of idw_curve_net. fit.tolerance is absolute here (model units).
IdwBuild build_idw(const PolyMesh& mesh, std::span<const Eigen::Vector3d> vertex_normals,
                   const IdwFitOptions& fit);

// For a warning: the first few folded patches (describe_folds of biquartic_build.hpp) and
// where IDW folds; empty when none folds.
std::string describe_folds(const IdwBuild& build);

// The fit figures that `build --method idw` prints and the Python build returns.
struct IdwFitSummary {
  int fewest_spans = 0;  // per direction, over the patches
  int most_spans = 0;
  double largest_error = 0;  // model units
};

// All zero for no fits.
IdwFitSummary summarize_fits(std::span<const IdwFit> fits);

// For tessellation, of the build's exact patch: position and first partials exact, second
// partials by central differences of the exact first partials (step 1e-6, one-sided within 1e-6
// of a side).
SurfaceJet idw_surface_jet(const IdwBuild& build, std::size_t patch, double u, double v);

}  // namespace meshspline::biquartic
