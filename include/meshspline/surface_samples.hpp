#pragma once
// Batched evaluation of a result: every patch sampled on one grid of parameters, or a list of
// (patch, u, v) points, giving positions and, on request, partial derivatives and unit normals.
// A grid is evaluated by tensor contraction (each patch's control points contracted along u once
// per grid row), not point by point. Patches are evaluated in parallel on oneTBB, each into its
// own slice, so the values are the same bits on any thread count.
#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

#include "meshspline/ids.hpp"
#include "meshspline/patch_source.hpp"

namespace meshspline {

// The values at n samples; the arrays a request does not ask for are empty.
struct SurfaceSamples {
  int derivatives = 0;                  // 0, 1 or 2
  std::vector<Eigen::Vector3d> point;   // S
  std::vector<Eigen::Vector3d> su, sv;  // derivatives >= 1
  std::vector<Eigen::Vector3d> normal;  // derivatives >= 1: S_u x S_v made unit, zero where the
                                        // parametrization is singular (kSingularParametrization)
  std::vector<Eigen::Vector3d> suu, suv, svv;  // derivatives == 2

  std::size_t size() const { return point.size(); }
};

// Each patch at u = u_start + grid_u[i] (u_end - u_start), v = v_start + grid_v[j] (v_end -
// v_start): sample (p grid_u.size() + i) grid_v.size() + j is patch p at (i, j). Throws
// InputError for derivatives outside 0..2 or a grid value outside [0, 1] (naming it).
SurfaceSamples sample_grid(const PatchSource& patches, std::span<const double> grid_u,
                           std::span<const double> grid_v, int derivatives);

// The k x k grid of fractions i / (k - 1) of each domain, k >= 2.
SurfaceSamples sample_grid(const PatchSource& patches, int k, int derivatives);

// Sample m is patch patch_ids[m] at (u[m], v[m]), parameters of that patch's own domain (as
// BSplineSurface::derivatives takes them). Each patch is made or visited once, however many
// samples it has. Throws InputError for spans of unequal lengths, naming the first sample whose
// patch does not exist or whose parameters are not finite, or else a sample outside its patch's
// domain (the first such of the lowest-numbered patch that has one).
SurfaceSamples evaluate_many(const PatchSource& patches, std::span<const PatchId> patch_ids,
                             std::span<const double> u, std::span<const double> v, int derivatives);

}  // namespace meshspline
