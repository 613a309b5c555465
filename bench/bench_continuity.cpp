// Continuity checker speed on n x n grids of bicubic patches (sewn by the geometric matcher
// or given adjacency), and fairness quadrature on the same sets. The g2 Coons surface of a
// corpus mesh checked from its held PatchSet and from its PatchSource, which makes each patch
// about four times (one thread, so that CPU time is all the work).
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <cmath>
#include <string>
#include <vector>

#include "meshspline/continuity.hpp"
#include "meshspline/coons.hpp"
#include "meshspline/fairness.hpp"
#include "meshspline/mesh_soup.hpp"

namespace {

using namespace meshspline;

// Bicubic Bezier patches over the unit square cells of [0, n]^2 with control points on the
// height field sin(x) cos(y): neighbours share their boundary control points (G0 exactly).
PatchSet height_field_grid(int n, bool with_adjacency) {
  PatchSet set;
  const std::vector<double> knots = {0, 0, 0, 0, 1, 1, 1, 1};
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      std::vector<Eigen::Vector3d> points;
      for (int a = 0; a < 4; ++a) {
        for (int b = 0; b < 4; ++b) {
          const double x = i + a / 3.0, y = j + b / 3.0;
          points.emplace_back(x, y, std::sin(x) * std::cos(y));
        }
      }
      Patch patch;
      patch.surface = BSplineSurface(3, 3, knots, knots, 4, 4, points);
      set.patches.push_back(patch);
    }
  }
  if (with_adjacency) {
    const auto id = [n](int i, int j) { return PatchId(i * n + j); };
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        if (i + 1 < n)
          set.adjacency.push_back({{id(i, j), PatchSide::kEast}, {id(i + 1, j), PatchSide::kWest}});
        if (j + 1 < n)
          set.adjacency.push_back(
              {{id(i, j), PatchSide::kNorth}, {id(i, j + 1), PatchSide::kSouth}});
      }
    }
  }
  return set;
}

void BM_CheckContinuityMatched(benchmark::State& state) {
  const PatchSet set = height_field_grid(static_cast<int>(state.range(0)), false);
  for (auto _ : state) benchmark::DoNotOptimize(check_continuity(set));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(set.patches.size()));
}
BENCHMARK(BM_CheckContinuityMatched)->Arg(16)->Arg(64)->Unit(benchmark::kMillisecond);

void BM_CheckContinuitySewn(benchmark::State& state) {
  const PatchSet set = height_field_grid(static_cast<int>(state.range(0)), true);
  for (auto _ : state) benchmark::DoNotOptimize(check_continuity(set));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(set.patches.size()));
}
BENCHMARK(BM_CheckContinuitySewn)->Arg(16)->Arg(64)->Unit(benchmark::kMillisecond);

const PolygonSoup& lefthanded() {
  static const PolygonSoup soup =
      read_polygon_soup(std::string(MESHSPLINE_TEST_DATA) + "/corpus/real/catmark_lefthanded.obj");
  return soup;
}

void BM_CheckCoonsPatchSet(benchmark::State& state) {
  const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  const PatchSet set = build_coons_surface(lefthanded()).patches;
  for (auto _ : state) benchmark::DoNotOptimize(check_continuity(set));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(set.patches.size()));
}
BENCHMARK(BM_CheckCoonsPatchSet)->Unit(benchmark::kMillisecond);

void BM_CheckCoonsPatchSource(benchmark::State& state) {
  const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  const CoonsSource source = build_coons_source(lefthanded());
  for (auto _ : state) benchmark::DoNotOptimize(check_continuity(*source.patches));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(source.patches->size()));
}
BENCHMARK(BM_CheckCoonsPatchSource)->Unit(benchmark::kMillisecond);

void BM_Fairness(benchmark::State& state) {
  const PatchSet set = height_field_grid(static_cast<int>(state.range(0)), false);
  for (auto _ : state) benchmark::DoNotOptimize(measure_fairness(set));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(set.patches.size()));
}
BENCHMARK(BM_Fairness)->Arg(16)->Arg(64)->Unit(benchmark::kMillisecond);

}  // namespace
