#pragma once
// Accuracy of a PatchSet against an analytic surface: the largest and the RMS distance of a
// dense sampling, absolute and relative to the surface's size (measuring-smoothness.md).
#include "meshspline/analytic_surface.hpp"
#include "meshspline/ids.hpp"
#include "meshspline/patch_set.hpp"

namespace meshspline {

struct DistanceOptions {
  // Per knot span per direction: the maximum is taken over a uniform grid of
  // samples_per_span + 1 points (span ends included), the RMS is area-weighted over
  // Gauss-Legendre nodes of this order.
  int samples_per_span = 8;  // 1..64
};

struct DistanceReport {
  int samples = 0;  // grid points the maximum is taken over
  // Sphere and cylinder: radius; torus: minor (tube) radius; plane: diagonal of the control
  // points' bounding box.
  double size = 0;
  double max_abs = 0;
  double rms_abs = 0;  // sqrt(integral d^2 dA / area)
  double max_rel = 0;  // max_abs / size
  double rms_rel = 0;
  PatchId worst_patch;  // where max_abs occurs; invalid for an empty set
  double worst_u = 0;
  double worst_v = 0;
};

// Throws InputError for an invalid surface (see validate), samples_per_span outside 1..64 or
// a patch without control points.
DistanceReport measure_distance(const PatchSet& patches, const AnalyticSurface& surface,
                                const DistanceOptions& options = {});

}  // namespace meshspline
