#pragma once
// Fairness of a PatchSet: the thin-plate energy, integral of (k1^2 + k2^2) dA, and the area,
// by Gauss-Legendre quadrature on every knot span of every patch, and the largest |k| seen
// at the quadrature nodes (measuring-smoothness.md).
#include <vector>

#include "meshspline/ids.hpp"
#include "meshspline/patch_set.hpp"

namespace meshspline {

struct FairnessOptions {
  int quadrature_order = 8;  // nodes per knot span per direction, 1..64
};

struct PatchFairness {
  double area = 0;
  double thin_plate_energy = 0;
  double max_abs_curvature = 0;  // over the quadrature nodes
  double max_u = 0;              // node where it occurs
  double max_v = 0;
  int singular_nodes = 0;  // nodes with a singular parametrization, left out of the sums
};

struct FairnessReport {
  int quadrature_order = 0;
  std::vector<PatchFairness> patches;
  double area = 0;
  double thin_plate_energy = 0;
  double max_abs_curvature = 0;
  PatchId max_curvature_patch;  // invalid for an empty set
  int singular_nodes = 0;
};

// Throws InputError for an order outside 1..64 or a patch without control points.
FairnessReport measure_fairness(const PatchSet& patches, const FairnessOptions& options = {});

}  // namespace meshspline
