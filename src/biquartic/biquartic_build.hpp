#pragma once
// --method biquartic: seed 001 on a quad mesh, open or closed. Curve net (curve_net.hpp),
// then one G1 biquartic patch per face (biquartic_patch.hpp), patch corner k at face
// corner k, so the patch normal S_u x S_v points to the side the face's counter-clockwise
// order is seen from.
#include <Eigen/Core>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "biquartic/biquartic_patch.hpp"
#include "biquartic/curve_net.hpp"
#include "biquartic/patch_fold.hpp"
#include "meshspline/biquartic.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/patch_set.hpp"

namespace meshspline::biquartic {

struct BiquarticBuild {
  PatchSet patches;  // one per face, patch i for face i; adjacency for every interior edge
  CurveNet net;
  double max_g1_residual = 0;  // largest biquartic_patch residual
  int min_rank = 24;           // smallest rank of a patch's G1 conditions
  // Patches whose normal turns against the curve net's (patch_fold.hpp), in patch order.
  std::vector<BiquarticFold> folds;
};

// "patch 3 (face 2, counted from 0) at (u, v) = (0.25, 0.5)" for the first few folds, and how
// many there are and how many edge normals turn over: for a warning. Empty when nothing folds.
std::string describe_folds(const PatchSet& patches, std::span<const BiquarticFold> folds,
                           std::size_t overturned_edges);
std::string describe_folds(const BiquarticBuild& build);

// vertex_normals: unit, one per mesh vertex. Candidate curve nets in order: arc tangent
// lengths with and without the curvature conditions, then chord lengths with and without
// (hermite_curve.hpp, curve_net.hpp); the patches on the first fold-free one are kept, else
// those with the fewest folded patches, the first of them (build.net says which net: none is
// fold-free on every mesh, docs/biquartic.md). Throws InputError naming the face when a face
// is not a quad, and the errors of build_curve_net.
BiquarticBuild build_biquartic(const PolyMesh& mesh,
                               std::span<const Eigen::Vector3d> vertex_normals);

// The four boundary curves of face f's patch, from the curve net.
PatchBoundaryCurves face_boundary(const PolyMesh& mesh, const CurveNet& net, FaceId f);

// Provenance and adjacency of a one-patch-per-quad PatchSet (patch i = face i, side k along
// the face's halfedge k); the surfaces are left empty.
PatchSet quad_patch_layout(const PolyMesh& mesh, std::string method);

// Any mesh, open or closed: a mesh with faces that are not quads, or quads with a T-corner
// (where the patch would have no normal), is first quadrangulated as for the Coons method
// (seed 000 Sec. 5, coons/quadrangulation.hpp, with these normals at input vertices and
// interpolated ones at added vertices); patches then carry the input face, and invalid ids at
// added corners and edges. kind picks build_biquartic or build_bicubic; pair_triangles as in
// coons::QuadrangulationOptions.
BiquarticBuild build_on_polygons(const PolyMesh& mesh,
                                 std::span<const Eigen::Vector3d> vertex_normals, PatchKind kind,
                                 bool pair_triangles = true);

// Fills build.patches with one patch of the kind per face of a quad mesh from build.net,
// with quad_patch_layout's provenance, and the largest residual and smallest rank.
void add_patches(const PolyMesh& mesh, PatchKind kind, BiquarticBuild& build);

// How require_normals_facing_faces names a vertex and a face of its mesh, and the likely cause
// it gives for a normal facing away from a face.
struct MeshElementNames {
  std::function<std::string(VertexId)> vertex;
  std::function<std::string(FaceId)> face;
  std::string facing_away_cause;
};

// For a mesh read from a file: "vertex N (counted from 0)", "face F (counted from 0)", flipped
// or inconsistent normals (or, where they were estimated, faces that fold over).
MeshElementNames input_mesh_names(const PolyMesh& mesh);

// InputError naming the vertex and face where a vertex normal is more than 90 degrees from
// the (Newell) normal of a face at that vertex, where a face has no area or a vertex no normal.
void require_normals_facing_faces(const PolyMesh& mesh,
                                  std::span<const Eigen::Vector3d> vertex_normals,
                                  const MeshElementNames& names);

// InputError unless every face of the mesh has four corners.
void require_quads(const PolyMesh& mesh, const char* method);

}  // namespace meshspline::biquartic
