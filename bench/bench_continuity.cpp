// Continuity checker speed on n x n grids of bicubic patches (sewn by the geometric matcher
// or given adjacency), and fairness quadrature on the same sets. The g2 Coons surface of a
// corpus mesh checked from its held PatchSet and from its PatchSource, which makes each patch
// twice (one thread, so that CPU time is all the work); the streamed build and check of g2 tori
// of 10k and 100k quads, counting the patches made.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "analysis/streamed_check.hpp"
#include "meshspline/continuity.hpp"
#include "meshspline/coons.hpp"
#include "meshspline/fairness.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/mesh_normals.hpp"
#include "meshspline/mesh_soup.hpp"
#include "torus_soup.hpp"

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

// A source's patches passed through, counting the calls of patch() and visit().
class CallCountingSource final : public PatchSource {
 public:
  explicit CallCountingSource(const PatchSource& source) : source_(source) {}

  const std::string& method() const override { return source_.method(); }
  std::size_t size() const override { return source_.size(); }
  const std::vector<PatchAdjacency>& adjacency() const override { return source_.adjacency(); }
  Patch patch(PatchId id) const override {
    ++patch_calls_;
    return source_.patch(id);
  }
  void visit(PatchId id, const std::function<void(const Patch&)>& use) const override {
    ++visit_calls_;
    source_.visit(id, use);
  }

  double patch_calls() const { return patch_calls_; }
  double visit_calls() const { return visit_calls_; }

 private:
  const PatchSource& source_;
  mutable std::atomic<long> patch_calls_ = 0;
  mutable std::atomic<long> visit_calls_ = 0;
};

// The n x m quad torus, its faces in row order or randomly permuted.
PolygonSoup torus(int n, int m, bool permuted) {
  PolygonSoup soup = bench::torus_soup(n, m);
  if (permuted) std::shuffle(soup.faces.begin(), soup.faces.end(), std::mt19937(6));
  return soup;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The command's streamed g2 build and check (build --method g2 -o x.mspb without the writer):
// wall seconds of build_coons_source (up to the edge data and the faces pass) and of the check
// with interpolation, the check's patch() and visit() calls per patch, and its second pass's
// most sides waiting for their boundary's other patch (and their MB) and partners made because
// the 64 MiB of waiting sides were full. Arguments: n, m, threads of the check's
// arena (16: more than the cores, for the waiting sides of as many fronts), permuted faces (0 / 1).
void BM_CheckCoonsTorusSource(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), m = static_cast<int>(state.range(1));
  const int threads = static_cast<int>(state.range(2));
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                  static_cast<std::size_t>(threads));
  tbb::task_arena arena(threads);
  const PolyMesh mesh(torus(n, m, state.range(3) != 0));
  const std::vector<Eigen::Vector3d> normals = vertex_normals(mesh).normals;
  double build_s = 0, check_s = 0, patch_calls = 0, visit_calls = 0;
  analysis::SecondPassFigures figures;
  for (auto _ : state) {
    auto start = std::chrono::steady_clock::now();
    const CoonsSource built = build_coons_source(mesh);
    build_s += seconds_since(start);
    const CallCountingSource source(*built.patches);
    start = std::chrono::steady_clock::now();
    arena.execute([&] {
      benchmark::DoNotOptimize(analysis::check_continuity(source, mesh.positions(), normals, {},
                                                          analysis::kWaitingSidesBytes, figures));
    });
    check_s += seconds_since(start);
    patch_calls += source.patch_calls();
    visit_calls += source.visit_calls();
  }
  const double runs = static_cast<double>(state.iterations()), patches = n * m;
  state.counters["build_s"] = build_s / runs;
  state.counters["check_s"] = check_s / runs;
  state.counters["patch_calls_per_patch"] = patch_calls / runs / patches;
  state.counters["visit_calls_per_patch"] = visit_calls / runs / patches;
  state.counters["most_waiting_sides"] = static_cast<double>(figures.most_waiting);
  state.counters["most_waiting_MB"] = static_cast<double>(figures.most_waiting_bytes) / 1e6;
  state.counters["partner_makes"] = static_cast<double>(figures.partner_makes);
}
BENCHMARK(BM_CheckCoonsTorusSource)
    ->ArgsProduct({{125}, {80}, {1, 2, 16}, {0, 1}})
    ->ArgsProduct({{400}, {250}, {1, 2, 16}, {0, 1}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

void BM_Fairness(benchmark::State& state) {
  const PatchSet set = height_field_grid(static_cast<int>(state.range(0)), false);
  for (auto _ : state) benchmark::DoNotOptimize(measure_fairness(set));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(set.patches.size()));
}
BENCHMARK(BM_Fairness)->Arg(16)->Arg(64)->Unit(benchmark::kMillisecond);

}  // namespace
