#pragma once
// The continuity report of a PatchSet: the measures defined in
// shared/notes/measuring-smoothness.md, along every shared patch boundary, at every vertex
// where patch corners meet, across every interior knot line with less than C2 continuity,
// and (optionally) at the vertices of the input mesh the surface should interpolate.
//
// All distances are divided by D, the diagonal of the bounding box of the control points
// (which contains the surface) unless the caller gives D. Angles are in radians. The G2
// jump is the spectral norm of the difference of the two shape operators expressed in one
// orthonormal tangent basis (1/length); relative, it is divided by max(|k1|, |k2|, 1/D)
// over both sides.
#include <Eigen/Core>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "meshspline/ids.hpp"
#include "meshspline/patch_set.hpp"
#include "meshspline/patch_source.hpp"

namespace meshspline {

enum class AdjacencySource {
  kAuto,        // the PatchSet's adjacency if it has any, else the geometric matcher
  kProvenance,  // PatchSet::adjacency only
  kGeometric,   // the geometric matcher only (adjacency of the PatchSet ignored)
};

struct ContinuityOptions {
  int samples = 33;  // per boundary and knot line, both ends included; at least 2
  AdjacencySource adjacency = AdjacencySource::kAuto;
  // Two boundary samples (or corners) coincide when closer than this times D.
  double match_tolerance = 1e-6;
  double diagonal = 0;  // D; 0: diagonal of the control points' bounding box
};

// The four measures at one sample, or their largest values along a curve.
struct Jumps {
  double g0 = 0;      // |S_A - S_B| / D
  double g1 = 0;      // angle between the unit normals
  double g2_abs = 0;  // spectral norm of the shape operator difference
  double g2_rel = 0;  // g2_abs / max(|k1|, |k2|, 1/D)
};

// Where along a boundary or knot line each maximum of Jumps occurs, as the parameter
// t in [0, 1] along the curve (for boundaries: along side a in its own direction).
struct JumpLocations {
  double g0 = 0;
  double g1 = 0;
  double g2_abs = 0;
  double g2_rel = 0;
};

struct BoundaryContinuity {
  PatchBoundary a;
  PatchBoundary b;
  // true: t along a meets 1 - t along b (both counter-clockwise, consistent orientation);
  // false: t meets t, so one patch's normal is flipped for G1 and G2.
  bool reversed = true;
  int samples = 0;
  Jumps max;
  JumpLocations at;
  int unmeasured_g1 = 0;  // samples where a normal was undefined (singular parametrization)
  int unmeasured_g2 = 0;  // samples where a curvature was undefined
};

// An interior knot line u = knot (direction 0, the line runs along v) or v = knot
// (direction 1) of multiplicity m with degree - m < 2, measured between the two knot spans.
struct KnotLineContinuity {
  PatchId patch;
  int direction = 0;
  double knot = 0;
  int multiplicity = 0;
  int samples = 0;
  Jumps max;
  JumpLocations at;  // t in [0, 1] along the other parameter's domain
  int unmeasured_g1 = 0;
  int unmeasured_g2 = 0;
};

struct PatchCorner {
  PatchId patch;
  int corner = 0;  // 0..3, see PatchSide
};

// Patch corners that meet at one point: linked through shared boundaries or closer than the
// match tolerance. The spreads are the largest pairwise differences among the corners.
struct VertexContinuity {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // of the first corner
  std::vector<PatchCorner> corners;
  Jumps spread;
  int unmeasured_g1 = 0;  // corners without a normal (e.g. a collapsed side's ends)
  int unmeasured_g2 = 0;
};

// Input mesh vertices against the surface. A vertex's corners are the patch corners that
// carry its VertexId, or if none does, the corners meeting at the nearest patch corner.
struct InterpolationReport {
  int vertices = 0;
  double position_max = 0;  // largest distance vertex - corner, / D
  VertexId position_worst;
  bool has_normals = false;  // some vertex had a (non-zero) normal and a corner normal
  double normal_max = 0;     // largest angle between the vertex normal and a corner normal
  VertexId normal_worst;
  int unmeasured_normals = 0;  // corners of vertices with a normal where the surface has none
};

// The largest value of one measure over a list, and which entry of the list it is in
// (index -1 and value 0 when the list is empty: the measure does not apply).
struct Extreme {
  double value = 0;
  int index = -1;
  bool applies() const { return index >= 0; }
};

struct ContinuityMaxima {
  Extreme g0, g1, g2_abs, g2_rel;                                      // into boundaries
  Extreme vertex_g0, vertex_g1, vertex_g2_abs, vertex_g2_rel;          // into vertices
  Extreme interior_g0, interior_g1, interior_g2_abs, interior_g2_rel;  // into knot_lines
};

struct ContinuityReport {
  double diagonal = 0;  // D
  int patches = 0;
  int samples = 0;
  AdjacencySource adjacency = AdjacencySource::kAuto;  // the source actually used
  std::vector<BoundaryContinuity> boundaries;          // shared patch boundaries
  std::vector<PatchBoundary> unmatched;                // sides that meet no other side
  std::vector<PatchBoundary> multiply_matched;         // sides that meet two or more
  std::vector<PatchBoundary> degenerate;               // collapsed sides (not boundaries)
  // Shared boundaries that contradict the patch orientations propagated through the others
  // (non-orientable or inconsistently sewn); the first patch of each component keeps its own.
  int orientation_conflicts = 0;
  std::vector<VertexContinuity> vertices;  // groups of at least two corners
  std::vector<KnotLineContinuity> knot_lines;
  std::optional<InterpolationReport> interpolation;
  ContinuityMaxima maxima;
};

// Throws InputError for options out of range, a patch without control points or adjacency
// that names a patch that does not exist.
ContinuityReport check_continuity(const PatchSet& patches, const ContinuityOptions& options = {});

// check_continuity plus the interpolation of the given vertices (normals empty, or one per
// vertex; a zero normal means none is prescribed for that vertex).
ContinuityReport check_continuity(const PatchSet& patches,
                                  std::span<const Eigen::Vector3d> vertex_positions,
                                  std::span<const Eigen::Vector3d> vertex_normals,
                                  const ContinuityOptions& options = {});

// The same reports, bit for bit, of the patches of a source read through PatchSource::visit,
// at most two at a time per thread. A first pass keeps of each patch its corner samples, knot
// lines and bounding box (about 0.8 kB; 0.9 kB more of side samples for the geometric
// matcher); a second makes each patch again, in breadth-first order through the boundaries: the
// first of a boundary's patches leaves its side's samples (6.6 kB at 33 samples) until the second
// comes, which measures the boundary. 2 makes a patch, one alive per thread; past 64 MiB of
// waiting samples a patch makes its boundary's other patch beside it instead (docs/checker.md).
ContinuityReport check_continuity(const PatchSource& patches,
                                  const ContinuityOptions& options = {});
ContinuityReport check_continuity(const PatchSource& patches,
                                  std::span<const Eigen::Vector3d> vertex_positions,
                                  std::span<const Eigen::Vector3d> vertex_normals,
                                  const ContinuityOptions& options = {});

// The report as JSON text with the keys of measuring-smoothness.md (null where a measure
// does not apply), a "worst" object locating each maximum, and the per-boundary list.
std::string to_json(const ContinuityReport& report);

const char* side_name(PatchSide side);  // "south", "east", "north", "west"

}  // namespace meshspline
