#pragma once
// The G2 (or G1) Coons B-spline surface of seed 000 through a closed quad-dominant mesh:
// multi-sided and T-corner facets are quadrangulated first (Sec. 5), then one Coons patch is
// built per quad (Sec. 3-6). docs/coons.md describes the stages.
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "meshspline/mesh.hpp"
#include "meshspline/mesh_normals.hpp"
#include "meshspline/patch_set.hpp"
#include "meshspline/patch_source.hpp"
#include "meshspline/triangles.hpp"

namespace meshspline {

enum class CoonsContinuity {
  kG2,  // degree (11, 11) patches with C2 interior knots, globally G2
  kG1,  // degree (6, 6) patches, globally G1
};

enum class CoonsTangents {
  kSpread,      // the star's corner angles, scaled to 2 pi, around the normal: fair on real meshes
  kRevolution,  // Sec. 4, Fig. 8-9 where it applies (valence 4), Eq. 10 elsewhere
  kClassic,     // Eq. 10: edges projected onto the tangent plane
};

// "spread", "revolution" or "classic"; `option` names the setting in the InputError otherwise.
CoonsTangents coons_tangents(std::string_view name, std::string_view option);

enum class CoonsTangentLength {
  kProjection,  // Eq. 10 as printed: the projected edge vector (short on curved stars)
  kChord,       // |V_i| = |v_i - v|: Eq. 11's normal curvature exact on circles
};

// The central vertex that the quadrangulation gives each face that is not a quad (Sec. 5.1).
enum class CoonsCentres {
  kFitted,  // on the quadric fitted to the face's corners and edge middles, positions and normals
  kPaper,   // Sec. 5.1 as printed: the mean of the w_i (tangent steps from the edge middles)
};

// The free tangential parts of the second cross-boundary derivatives at the patch corners
// (Sec. 6.6, g2 only).
enum class CoonsSecondCross {
  kFair,         // at the least thin-plate energy of the Coons patch (docs/coons.md, "Where we
                 // depart"; with faired interiors it changes little and costs much)
  kLeastChange,  // the paper's least change of the proposals
};

// The control points of each patch inside the bands that its continuity conditions fix.
enum class CoonsInterior {
  kFair,   // at the least thin-plate energy for the bands, where the patch bends less so
           // (docs/coons.md, "Where we depart")
  kCoons,  // as the Coons Boolean sum of Sec. 6.7 fills them
};

struct CoonsOptions {
  CoonsContinuity continuity = CoonsContinuity::kG2;
  CoonsTangents tangents = CoonsTangents::kSpread;
  CoonsTangentLength tangent_length = CoonsTangentLength::kChord;
  CoonsCentres centres = CoonsCentres::kFitted;
  NormalPolicy normals = NormalPolicy::kAuto;  // mesh_normals.hpp
  Triangles triangles = Triangles::kPaired;
  CoonsSecondCross second_cross = CoonsSecondCross::kLeastChange;
  CoonsInterior interior = CoonsInterior::kFair;
};

// Seconds per stage.
struct CoonsStageSeconds {
  double quadrangulation = 0;
  double vertices = 0;
  double edges = 0;
  double faces = 0;
};

// The input mesh's vertices, numbered as PolyMesh numbers them (as Patch::corners are), and the
// unit normal the surface interpolates at each (CoonsOptions::normals'): the data
// check_continuity's interpolation report compares the surface against.
struct CoonsInterpolatedVertices {
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector3d> normals;
};

// What a build finds besides the patches.
struct CoonsFigures {
  std::size_t quads = 0;  // faces after quadrangulation
  // Largest distance between the corner partials that the two sides at a patch corner imply
  // (zero up to rounding when every patch reproduces its data).
  double max_corner_mismatch = 0;
  // Largest residual of the vertex compatibility systems of Sec. 6.5-6.6 (g2 only).
  double max_compatibility_residual = 0;
  int degree_u = 0;  // largest over the patches
  int degree_v = 0;
  CoonsStageSeconds seconds;
  CoonsInterpolatedVertices vertices;
  // Vertices where the file gives normals but not a usable one (VertexNormals::replaced), for
  // describe_replaced_normals.
  std::vector<ReplacedNormal> replaced_normals;
};

struct CoonsSurface : CoonsFigures {
  PatchSet patches;  // one per quad; Patch::face is the input face the quad is part of
};

// Normals as CoonsOptions::normals says (vertex_normals). Throws InputError, naming the
// element, when the mesh is open, has a degenerate face or a vertex of valence below 3, or when
// a vertex frame cannot be built (a fold).
CoonsSurface build_coons_surface(const PolyMesh& mesh, const CoonsOptions& options = {});

// The same from a polygon soup (as read from a file): the soup is validated first, so the
// messages give the file's line numbers, and under NormalPolicy::kFile its faces must name only
// normals it defines (require_defined_normals).
CoonsSurface build_coons_surface(const PolygonSoup& soup, const CoonsOptions& options = {});

// The same surface with its patches made one at a time when asked, from the data the edges stage
// leaves (0.27 GB at 100k quads, against 2.2 GB for the patches held): PatchSource::patch(i)
// equals CoonsSurface::patches.patches[i] bit for bit. The figures come from every patch made
// once and dropped (the faces stage, seconds.faces).
struct CoonsSource : CoonsFigures {
  std::unique_ptr<PatchSource> patches;  // thread-safe
};

// As build_coons_surface, with the same errors.
CoonsSource build_coons_source(const PolyMesh& mesh, const CoonsOptions& options = {});
CoonsSource build_coons_source(const PolygonSoup& soup, const CoonsOptions& options = {});

}  // namespace meshspline
