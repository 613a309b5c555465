#pragma once
// The G1 biquartic surface of seed 001 (Xue, Demkowicz, Rachowicz) through a quad mesh, open
// or closed, with prescribed or estimated normals, and its bicubic Hermite variant (Sec. 4.2,
// G1 only approximately). A mesh with other faces, or with quads that have a T-corner, is first
// quadrangulated as for the Coons method. docs/biquartic.md describes the stages.
#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "meshspline/mesh.hpp"
#include "meshspline/mesh_normals.hpp"
#include "meshspline/patch_set.hpp"
#include "meshspline/triangles.hpp"

namespace meshspline {

enum class BiquarticKind {
  kBiquartic,  // Sec. 3: G1 biquartic patches
  kBicubic,    // Sec. 4.2: bicubic Hermite patches, twists fitted by least squares
};

// A patch whose normal S_u x S_v turns against the normals the curve net asks for (a fold,
// which G1 alone does not exclude: docs/biquartic.md), at the worst point of a 17 x 17 grid.
struct BiquarticFold {
  PatchId patch;
  double u = 0, v = 0;  // where the cosine is smallest
  double cosine = 0;    // of the angle between S_u x S_v and the expected normal there, <= 0
};

// Which of the candidate curve nets the biquartic build kept (docs/biquartic.md, "Candidate
// nets"): the first whose patches do not fold, else the first with the fewest folded patches.
struct BiquarticNet {
  bool chord_lengths = false;         // tangent magnitudes from the chords, else the arc rule
  bool curvature_conditions = false;  // at odd-valence vertices, imposed and met
};

struct BiquarticOptions {
  BiquarticKind kind = BiquarticKind::kBiquartic;
  NormalPolicy normals = NormalPolicy::kAuto;  // mesh_normals.hpp
  Triangles triangles = Triangles::kPaired;  // when a mesh that is not all quads is quadrangulated
};

struct BiquarticSurface {
  PatchSet patches;            // one per quad; Patch::face is the input face
  double max_g1_residual = 0;  // largest residual of a patch's G1 conditions (0 up to rounding: G1)
  int min_rank = 0;            // smallest rank of a patch's G1 conditions
  std::vector<BiquarticFold> folds;  // in patch order; empty when no patch folds
  int overturned_edges = 0;          // edges whose normal field turns over
  BiquarticNet net;                  // kBiquartic; kBicubic has no candidates
  // Built with BiquarticOptions: vertices where the file gives normals but not a usable one
  // (VertexNormals::replaced), for describe_replaced_normals.
  std::vector<ReplacedNormal> replaced_normals;
};

// "3 of 96 patches fold (...): patch 3 (face 1, corners at vertices ...) at (u, v) = (...)"
// for the first few, for a warning; empty when no patch folds.
std::string describe_folds(const BiquarticSurface& surface);

// "chord tangent lengths, odd-valence curvature conditions (the first of the 4 candidate nets
// without folds)", or "... (fewest folds: 13 patches; every candidate net folds)": for a summary
// of a kBiquartic build.
std::string describe_net(const BiquarticSurface& surface);

// vertex_normals: one unit normal per mesh vertex. Throws InputError naming the edge or vertex
// where the curve net cannot be built.
BiquarticSurface build_biquartic_surface(const PolyMesh& mesh,
                                         std::span<const Eigen::Vector3d> vertex_normals,
                                         BiquarticKind kind = BiquarticKind::kBiquartic,
                                         Triangles triangles = Triangles::kPaired);

// With the mesh's normals as BiquarticOptions::normals says (vertex_normals).
BiquarticSurface build_biquartic_surface(const PolyMesh& mesh,
                                         const BiquarticOptions& options = {});

}  // namespace meshspline
