#pragma once
// The shape of a result beside its continuity (docs/measuring-smoothness.md, "Shape"): how far
// each patch strays from the input face it stands on, the curvature sampled as kh (free of
// scale), the thin-plate energy, the two-sided distance to the input mesh, and places for the
// self-intersections and the ratios to the Catmull-Clark limit surface of the input.
//
// h of a patch is the largest distance between two corners of the input face it stands on
// (Patch::face valid and the input mesh given), otherwise between the patch's own 4 corners.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "meshspline/continuity.hpp"
#include "meshspline/curvature_samples.hpp"
#include "meshspline/ids.hpp"
#include "meshspline/mesh_soup.hpp"
#include "meshspline/patch_set.hpp"
#include "meshspline/patch_source.hpp"
#include "meshspline/self_intersection.hpp"

namespace meshspline {

// The limits past which shape_warning warns.
inline constexpr double kShapeDevLimit = 0.5;   // dev: distance from the input face / h
inline constexpr double kShapeKhP99Limit = 10;  // p99 of kh

struct ShapeReport {
  int patches = 0;
  double diagonal = 0;  // D: the input mesh's bounding-box diagonal; 0 without a mesh
  // Fidelity: per patch, the largest distance of its samples from its reference quad, / h.
  std::vector<double> dev;  // one per patch
  double dev_max = 0;
  PatchId dev_worst;  // invalid for an empty set
  double dev_p99 = 0;
  // Two-sided Hausdorff distance between the surface and the input mesh, / D; with a mesh only.
  std::optional<double> hausdorff_rel;
  // kh = max(|k1|, |k2|) h on the grid of CurvatureSampling.
  Percentiles kh;
  PatchId kh_worst;  // patch of the largest kh
  int singular_samples = 0;
  double thin_plate_energy = 0;  // sum over the patches of integral (k1^2 + k2^2) dA
  double area = 0;
  // Filled by the self-intersection test and from the subdivision reference.
  std::optional<SelfIntersections> self_intersections;
  std::optional<double> kh_p99_vs_subdivision;  // kh.p99 / the reference's
  std::optional<double> energy_vs_subdivision;  // thin_plate_energy / the reference's
};

// h of every patch (see above); mesh may be null.
std::vector<double> patch_face_sizes(const PatchSource& patches, const PolygonSoup* mesh);

// The kh samples, singular samples and thin-plate energy of every patch, h[p] being patch p's
// face size. The source is read one patch at a time (PatchSource::visit), in parallel; the result
// does not depend on the thread count. Throws InputError if h has not one entry per patch, or
// for a sampling grid outside 1..256 or quadrature order outside 1..64.
CurvatureSamples patch_curvature_samples(const PatchSource& patches, std::span<const double> h,
                                         const CurvatureSampling& sampling = {});
CurvatureSamples patch_curvature_samples(const PatchSet& patches, std::span<const double> h,
                                         const CurvatureSampling& sampling = {});

// Every measure above, each patch made once; the self-intersections (find_self_intersections)
// only of a PatchSet, which holds its patches (a source is read a patch at a time). mesh: the
// input (for h, the reference quads and the Hausdorff distance), or null. reference: the
// subdivision surface's samples, for the ratios, or null. The Hausdorff distance from the mesh to
// the surface is taken to a tessellation of the patches (see the doc).
ShapeReport measure_shape(const PatchSource& patches, const PolygonSoup* mesh,
                          const CurvatureSamples* reference = nullptr,
                          const CurvatureSampling& sampling = {});
ShapeReport measure_shape(const PatchSet& patches, const PolygonSoup* mesh,
                          const CurvatureSamples* reference = nullptr,
                          const CurvatureSampling& sampling = {});

// measure_shape against the input mesh, with the ratios to its Catmull-Clark limit surface
// (subdivision_curvature_samples.hpp). Throws InputError where the mesh is not manifold.
ShapeReport measure_shape_against_subdivision(const PatchSource& patches, const PolygonSoup& mesh,
                                              const CurvatureSampling& sampling = {});
ShapeReport measure_shape_against_subdivision(const PatchSet& patches, const PolygonSoup& mesh,
                                              const CurvatureSampling& sampling = {});

// One line, "shape: dev/h max ... (patch p), p99 ...; hausdorff/D ...; kh p50 ... p90 ... p99
// ... max ...; thin-plate energy ...", with the ratios and self-intersections when known.
std::string shape_summary(const ShapeReport& report);

// A warning naming the worst patch when dev_max > kShapeDevLimit or kh.p99 > kShapeKhP99Limit,
// and the widest pair when patches intersect; empty for a fair result.
std::optional<std::string> shape_warning(const ShapeReport& report);

// The continuity report's JSON (to_json) with the keys shape_dev_max, shape_dev_p99,
// shape_dev_worst_patch, shape_hausdorff_rel, shape_kh_p50, shape_kh_p90, shape_kh_p99,
// shape_kh_max, shape_kh_worst_patch, shape_singular_samples, shape_thin_plate_energy,
// shape_self_intersections, shape_kh_p99_vs_subdivision, shape_energy_vs_subdivision (null where
// a measure does not apply).
std::string to_json(const ContinuityReport& continuity, const ShapeReport& shape);

}  // namespace meshspline
