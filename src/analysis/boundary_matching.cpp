#include "meshspline/boundary_matching.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <string>

#include "analysis/point_grid.hpp"
#include "analysis/side_samples.hpp"
#include "analysis/surface_sample.hpp"
#include "meshspline/error.hpp"

namespace meshspline {

analysis::SideSamples analysis::sample_side(const BSplineSurface& surface, PatchSide side) {
  SideSamples samples;
  for (int i = 0; i < kMatchSamples; ++i) {
    const Eigen::Vector2d uv = side_parameter(surface, side, i, kMatchSamples);
    samples[static_cast<std::size_t>(i)] = surface.evaluate(uv.x(), uv.y());
  }
  return samples;
}

namespace {

using analysis::SideSamples;

bool is_collapsed(const SideSamples& s, double tolerance) {
  return std::all_of(s.begin(), s.end(),
                     [&](const Eigen::Vector3d& p) { return (p - s[0]).norm() <= tolerance; });
}

// 0: no match, 1: t meets 1 - t, 2: t meets t.
int coincidence(const SideSamples& a, const SideSamples& b, double tolerance) {
  bool reversed = true;
  bool forward = true;
  for (int i = 0; i < kMatchSamples; ++i) {
    reversed = reversed && (a[i] - b[kMatchSamples - 1 - i]).norm() <= tolerance;
    forward = forward && (a[i] - b[i]).norm() <= tolerance;
  }
  if (reversed) return 1;
  return forward ? 2 : 0;
}

PatchBoundary boundary_of(std::size_t side_index) {
  return {PatchId(side_index / 4), static_cast<PatchSide>(side_index % 4)};
}

}  // namespace

bool is_degenerate_side(const BSplineSurface& surface, PatchSide side, double tolerance) {
  return is_collapsed(analysis::sample_side(surface, side), tolerance);
}

BoundaryMatching match_boundaries(const PatchSet& patches, double tolerance) {
  std::vector<SideSamples> samples(4 * patches.patches.size());
  tbb::parallel_for(std::size_t{0}, samples.size(), [&](std::size_t s) {
    samples[s] =
        analysis::sample_side(patches.patches[s / 4].surface, static_cast<PatchSide>(s % 4));
  });
  return analysis::match_side_samples(samples, tolerance);
}

BoundaryMatching analysis::match_side_samples(const std::vector<SideSamples>& samples,
                                              double tolerance) {
  if (!(tolerance > 0)) {
    throw InputError("boundary matching tolerance must be positive, got " +
                     std::to_string(tolerance));
  }
  const std::size_t side_count = samples.size();
  BoundaryMatching matching;
  std::vector<Eigen::Vector3d> midpoints(side_count);
  std::vector<bool> collapsed(side_count);
  for (std::size_t s = 0; s < side_count; ++s) {
    midpoints[s] = samples[s][kMatchSamples / 2];
    collapsed[s] = is_collapsed(samples[s], tolerance);
  }
  const analysis::PointGrid grid(midpoints, tolerance);

  // partners[s]: the other sides whose samples coincide with side s, and how.
  std::vector<std::vector<std::pair<std::size_t, int>>> partners(side_count);
  tbb::parallel_for(std::size_t{0}, side_count, [&](std::size_t s) {
    if (collapsed[s]) return;
    for (int other : grid.within(midpoints[s], tolerance)) {
      const auto o = static_cast<std::size_t>(other);
      if (o == s || collapsed[o]) continue;
      const int how = coincidence(samples[s], samples[o], tolerance);
      if (how != 0) partners[s].emplace_back(o, how);
    }
  });

  for (std::size_t s = 0; s < side_count; ++s) {
    if (collapsed[s]) {
      matching.degenerate.push_back(boundary_of(s));
    } else if (partners[s].empty()) {
      matching.unmatched.push_back(boundary_of(s));
    } else if (partners[s].size() > 1) {
      matching.multiply_matched.push_back(boundary_of(s));
    } else {
      const auto [o, how] = partners[s].front();
      // Each pair once, from its lower side; a partner that itself meets several sides is
      // listed as multiply matched, not as a match.
      if (s < o && partners[o].size() == 1) {
        matching.matches.push_back({{boundary_of(s), boundary_of(o)}, how == 1});
      } else if (partners[o].size() > 1) {
        matching.multiply_matched.push_back(boundary_of(s));
      }
    }
  }
  return matching;
}

}  // namespace meshspline
