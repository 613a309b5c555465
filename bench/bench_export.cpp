// Export time and file size per patch for a 10k-patch result: a 100 x 100 grid of bicubic
// Bezier patches on the wavy height field z = 0.2 sin(x) cos(1.3 y). Neighbouring patches
// take their shared boundary rows from one global control grid, so the set is watertight.
// Then the native format's two encodings, .msp (JSON text) and .mspb (BJData), written and
// read back for a 10k-patch G2 Coons result (a 100 x 100 torus, degree 11, 30 x 30 control
// points per patch).
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "io/read_result.hpp"
#include "io/write_result.hpp"
#include "meshspline/coons.hpp"
#include "meshspline/mesh_soup.hpp"
#include "meshspline/patch_set.hpp"

namespace {

using meshspline::BSplineSurface;
using meshspline::Patch;
using meshspline::PatchAdjacency;
using meshspline::PatchId;
using meshspline::PatchSet;
using meshspline::PatchSide;

PatchSet wavy_grid(int n) {
  const int points_per_side = 3 * n + 1;
  const auto height = [](double x, double y) { return 0.2 * std::sin(x) * std::cos(1.3 * y); };
  PatchSet set;
  set.method = "bench-grid";
  const std::vector<double> knots = {0, 0, 0, 0, 1, 1, 1, 1};
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      std::vector<Eigen::Vector3d> points;
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          const double x = 10.0 * (3 * a + i) / (points_per_side - 1);
          const double y = 10.0 * (3 * b + j) / (points_per_side - 1);
          points.emplace_back(x, y, height(x, y));
        }
      Patch patch;
      patch.surface = BSplineSurface(3, 3, knots, knots, 4, 4, points);
      set.patches.push_back(patch);
      const int id = a * n + b;
      if (a + 1 < n)
        set.adjacency.push_back(
            {{PatchId(id), PatchSide::kEast}, {PatchId(id + n), PatchSide::kWest}});
      if (b + 1 < n)
        set.adjacency.push_back(
            {{PatchId(id), PatchSide::kNorth}, {PatchId(id + 1), PatchSide::kSouth}});
    }
  return set;
}

const PatchSet& grid_10k() {
  static const PatchSet set = wavy_grid(100);
  return set;
}

void per_patch_counters(benchmark::State& state, const PatchSet& set,
                        const std::filesystem::path& path) {
  const double patches = static_cast<double>(set.patches.size());
  state.counters["bytes_per_patch"] =
      static_cast<double>(std::filesystem::file_size(path)) / patches;
  state.counters["s_per_patch"] = benchmark::Counter(
      patches, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void export_to(benchmark::State& state, const std::string& extension,
               meshspline::io::ExportOptions options) {
  const PatchSet& set = grid_10k();
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("meshspline-bench-export" + extension);
  for (auto _ : state) meshspline::io::write_result(set, path, options);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * set.patches.size()));
  per_patch_counters(state, set, path);
  std::filesystem::remove(path);
}

void BM_ExportStep(benchmark::State& state) {
  export_to(state, ".step", {"grid.obj", {}, false});
}
void BM_ExportIges(benchmark::State& state) {
  export_to(state, ".iges", {"grid.obj", {}, false});
}
void BM_ExportNative(benchmark::State& state) {
  export_to(state, ".msp", {"grid.obj", {}, false});
}
void BM_ExportPlyBinary9(benchmark::State& state) {
  export_to(state, ".ply", {"grid.obj", {9, 0}, false});
}
void BM_ExportObj9(benchmark::State& state) {
  export_to(state, ".obj", {"grid.obj", {9, 0}, false});
}

const PatchSet& g2_torus_10k() {
  static const PatchSet set = [] {
    const int n = 100, m = 100;
    const double R = 2.0, r = 1.0;
    meshspline::PolygonSoup soup;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j) {
        const double u = 2 * std::numbers::pi * i / n, v = 2 * std::numbers::pi * j / m;
        soup.positions.emplace_back((R + r * std::cos(v)) * std::cos(u),
                                    (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
      }
    const auto id = [&](int i, int j) { return meshspline::VertexId((i % n) * m + (j % m)); };
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j)
        soup.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    return meshspline::build_coons_surface(soup).patches;
  }();
  return set;
}

std::filesystem::path g2_file(const std::string& extension) {
  return std::filesystem::temp_directory_path() / ("meshspline-bench-g2" + extension);
}

void BM_WriteG2(benchmark::State& state, const std::string& extension) {
  const PatchSet& set = g2_torus_10k();
  const std::filesystem::path path = g2_file(extension);
  for (auto _ : state) meshspline::io::write_result(set, path, {"torus.obj", {}, false});
  per_patch_counters(state, set, path);
  std::filesystem::remove(path);
}

void BM_ReadG2(benchmark::State& state, const std::string& extension) {
  const PatchSet& set = g2_torus_10k();
  const std::filesystem::path path = g2_file(extension);
  meshspline::io::write_result(set, path, {"torus.obj", {}, false});
  for (auto _ : state) benchmark::DoNotOptimize(meshspline::io::read_result(path).patches.data());
  per_patch_counters(state, set, path);
  std::filesystem::remove(path);
}

BENCHMARK_CAPTURE(BM_WriteG2, msp, ".msp")->Unit(benchmark::kSecond)->Iterations(2);
BENCHMARK_CAPTURE(BM_WriteG2, mspb, ".mspb")->Unit(benchmark::kSecond)->Iterations(2);
BENCHMARK_CAPTURE(BM_ReadG2, msp, ".msp")->Unit(benchmark::kSecond)->Iterations(2);
BENCHMARK_CAPTURE(BM_ReadG2, mspb, ".mspb")->Unit(benchmark::kSecond)->Iterations(2);
BENCHMARK(BM_ExportStep)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_ExportIges)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_ExportNative)->Unit(benchmark::kSecond)->Iterations(3);
BENCHMARK(BM_ExportPlyBinary9)->Unit(benchmark::kSecond)->Iterations(3);
BENCHMARK(BM_ExportObj9)->Unit(benchmark::kSecond)->Iterations(3);

}  // namespace
