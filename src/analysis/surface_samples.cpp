#include "meshspline/surface_samples.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <optional>
#include <string>

#include <tbb/enumerable_thread_specific.h>

#include "analysis/visit_isolated.hpp"
#include "base/decimal.hpp"
#include "base/parallel_for_lowest_error.hpp"
#include "meshspline/error.hpp"
#include "meshspline/surface_jet.hpp"
#include "spline/grid_partials.hpp"
#include "spline/parameter_samples.hpp"

namespace meshspline {
namespace {

using Eigen::Vector3d;

void require_derivatives(int derivatives) {
  if (derivatives < 0 || derivatives > 2) {
    throw InputError("derivatives must be 0, 1 or 2, not " + std::to_string(derivatives));
  }
}

SurfaceSamples sized(std::size_t n, int derivatives) {
  SurfaceSamples samples;
  samples.derivatives = derivatives;
  samples.point.resize(n);
  if (derivatives >= 1) {
    samples.su.resize(n);
    samples.sv.resize(n);
    samples.normal.resize(n);
  }
  if (derivatives == 2) {
    samples.suu.resize(n);
    samples.suv.resize(n);
    samples.svv.resize(n);
  }
  return samples;
}

// Where grid_partials writes the samples from `first` on.
spline::GridPartials partials_at(SurfaceSamples& samples, std::size_t first) {
  const auto at = [&](std::vector<Vector3d>& values) {
    return values.empty() ? nullptr : values.data() + first;
  };
  return {at(samples.point), at(samples.su),  at(samples.sv),
          at(samples.suu),   at(samples.suv), at(samples.svv)};
}

void fill_normals(SurfaceSamples& samples, std::size_t first, std::size_t count) {
  if (samples.derivatives == 0) return;
  SurfaceJet jet;
  for (std::size_t m = first; m < first + count; ++m) {
    jet.su = samples.su[m];
    jet.sv = samples.sv[m];
    samples.normal[m] = unit_normal(jet).value_or(Vector3d::Zero());
  }
}

void require_fractions(std::span<const double> grid, const char* name) {
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (!(grid[i] >= 0.0 && grid[i] <= 1.0)) {
      throw InputError(std::string(name) + "[" + std::to_string(i) + "] is " +
                       base::decimal(grid[i]) +
                       ": grid values are fractions of the domain, in [0, 1]");
    }
  }
}

}  // namespace

SurfaceSamples sample_grid(const PatchSource& patches, std::span<const double> grid_u,
                           std::span<const double> grid_v, int derivatives) {
  require_derivatives(derivatives);
  require_fractions(grid_u, "grid_u");
  require_fractions(grid_v, "grid_v");
  const std::size_t per_patch = grid_u.size() * grid_v.size();
  SurfaceSamples samples = sized(patches.size() * per_patch, derivatives);
  // The bases of the last patch each thread sampled: the patches of a result mostly share knots.
  tbb::enumerable_thread_specific<std::array<std::optional<spline::GridBasis>, 2>> bases;
  const auto basis = [&](std::optional<spline::GridBasis>& cached, const std::vector<double>& knots,
                         int degree, std::span<const double> grid) -> const spline::GridBasis& {
    if (!cached || cached->degree != degree || cached->knots != knots) {
      std::vector<double> ts(grid.size());
      for (std::size_t i = 0; i < ts.size(); ++i)
        ts[i] = spline::along(grid[i], knots[degree], knots[knots.size() - 1 - degree]);
      cached = spline::grid_basis(knots, degree, ts, derivatives);
    }
    return *cached;
  };
  base::parallel_for_lowest_error(patches.size(), [&](std::size_t p) {
    analysis::visit_isolated(patches, PatchId(p), [&](const Patch& patch) {
      const BSplineSurface& s = patch.surface;
      auto& [u, v] = bases.local();
      spline::grid_partials(s, basis(u, s.knots_u(), s.degree_u(), grid_u),
                            basis(v, s.knots_v(), s.degree_v(), grid_v),
                            partials_at(samples, p * per_patch));
      fill_normals(samples, p * per_patch, per_patch);
    });
  });
  return samples;
}

SurfaceSamples sample_grid(const PatchSource& patches, int k, int derivatives) {
  if (k < 2) throw InputError("a grid needs k >= 2 samples per side, not " + std::to_string(k));
  std::vector<double> grid(static_cast<std::size_t>(k));
  for (int i = 0; i < k; ++i) grid[i] = static_cast<double>(i) / (k - 1);
  grid.back() = 1.0;
  return sample_grid(patches, grid, grid, derivatives);
}

SurfaceSamples evaluate_many(const PatchSource& patches, std::span<const PatchId> patch_ids,
                             std::span<const double> u, std::span<const double> v,
                             int derivatives) {
  require_derivatives(derivatives);
  if (u.size() != patch_ids.size() || v.size() != patch_ids.size()) {
    throw InputError("evaluate_many: " + std::to_string(patch_ids.size()) + " patch ids, " +
                     std::to_string(u.size()) + " u and " + std::to_string(v.size()) +
                     " v values; they must be as many");
  }
  for (std::size_t m = 0; m < patch_ids.size(); ++m) {
    if (!patch_ids[m].valid() || patch_ids[m].index() >= patches.size()) {
      throw InputError("sample " + std::to_string(m) + ": patch " +
                       std::to_string(patch_ids[m].value) + " does not exist (" +
                       std::to_string(patches.size()) + " patches)");
    }
    if (!std::isfinite(u[m]) || !std::isfinite(v[m])) {
      throw InputError("sample " + std::to_string(m) + ": the parameters are not finite");
    }
  }
  // Samples in patch order (stable), so that each patch is visited once.
  std::vector<std::size_t> order(patch_ids.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return patch_ids[a].value < patch_ids[b].value;
  });
  std::vector<std::size_t> group_start;
  for (std::size_t g = 0; g < order.size(); ++g) {
    if (g == 0 || patch_ids[order[g]] != patch_ids[order[g - 1]]) group_start.push_back(g);
  }
  group_start.push_back(order.size());

  SurfaceSamples samples = sized(patch_ids.size(), derivatives);
  base::parallel_for_lowest_error(group_start.size() - 1, [&](std::size_t g) {
    const PatchId id = patch_ids[order[group_start[g]]];
    analysis::visit_isolated(patches, id, [&](const Patch& patch) {
      const BSplineSurface& s = patch.surface;
      for (std::size_t at = group_start[g]; at < group_start[g + 1]; ++at) {
        const std::size_t m = order[at];
        if (!(u[m] >= s.u_start() && u[m] <= s.u_end() && v[m] >= s.v_start() &&
              v[m] <= s.v_end())) {
          throw InputError("sample " + std::to_string(m) + ": (" + base::decimal(u[m]) + ", " +
                           base::decimal(v[m]) + ") is outside the domain [" +
                           base::decimal(s.u_start()) + ", " + base::decimal(s.u_end()) + "] x [" +
                           base::decimal(s.v_start()) + ", " + base::decimal(s.v_end()) +
                           "] of patch " + std::to_string(id.value));
        }
        const SurfacePartials d = s.derivatives(u[m], v[m], derivatives, derivatives);
        samples.point[m] = d(0, 0);
        if (derivatives >= 1) {
          samples.su[m] = d(1, 0);
          samples.sv[m] = d(0, 1);
          fill_normals(samples, m, 1);
        }
        if (derivatives == 2) {
          samples.suu[m] = d(2, 0);
          samples.suv[m] = d(1, 1);
          samples.svv[m] = d(0, 2);
        }
      }
    });
  });
  return samples;
}

}  // namespace meshspline
