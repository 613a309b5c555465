// Seed 001 G1 biquartic and bicubic constructions on tori of n x m quads (1k, 10k, 100k), on
// 1 and 2 oneTBB threads (third argument): wall time for the curve net (curves, cubic normals,
// vertex enclosure and consistency) and for the patches with their fold check, and per patch;
// cpu_ms_per_patch is the process CPU time (all threads) per patch, which on one thread does
// not depend on what else runs on the machine. Run beside BM_CoonsTorus (bench_coons.cpp, one
// thread, CPU time), which uses the same tori.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <numbers>
#include <utility>

#include "biquartic/bicubic_build.hpp"
#include "biquartic/biquartic_build.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/mesh_soup.hpp"

namespace {

using namespace meshspline;

struct Torus {
  PolyMesh mesh;
  std::vector<Eigen::Vector3d> normals;  // exact
};

// R = 2, r = 1; vertex (i, j) at angles 2 pi i / n around the axis, 2 pi j / m around the tube.
Torus torus(int n, int m) {
  PolygonSoup soup;
  std::vector<Eigen::Vector3d> normals;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double u = 2 * std::numbers::pi * i / n, v = 2 * std::numbers::pi * j / m;
      const Eigen::Vector3d radial(std::cos(u), std::sin(u), 0);
      const Eigen::Vector3d normal = std::cos(v) * radial + Eigen::Vector3d(0, 0, std::sin(v));
      soup.positions.push_back(2.0 * radial + normal);
      normals.push_back(normal);
    }
  const auto id = [&](int i, int j) { return VertexId((i % n) * m + (j % m)); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
      soup.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return {PolyMesh(soup), normals};
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double cpu_seconds_since(std::clock_t start) {
  return static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
}

void BM_BiquarticTorus(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), m = static_cast<int>(state.range(1));
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                    static_cast<std::size_t>(state.range(2)));
  const Torus t = torus(n, m);
  double net = 0, total = 0, cpu_net = 0, cpu_total = 0;
  for (auto _ : state) {
    auto start = std::chrono::steady_clock::now();
    std::clock_t cpu_start = std::clock();
    benchmark::DoNotOptimize(biquartic::build_curve_net(t.mesh, t.normals).edges.data());
    net += seconds_since(start);
    cpu_net += cpu_seconds_since(cpu_start);
    start = std::chrono::steady_clock::now();
    cpu_start = std::clock();
    const biquartic::BiquarticBuild build = biquartic::build_biquartic(t.mesh, t.normals);
    total += seconds_since(start);
    cpu_total += cpu_seconds_since(cpu_start);
    benchmark::DoNotOptimize(build.patches.patches.data());
  }
  const double runs = static_cast<double>(state.iterations());
  state.counters["curve_net_s"] = net / runs;
  state.counters["patches_s"] = (total - net) / runs;
  state.counters["ms_per_patch"] = 1e3 * total / runs / (n * m);
  state.counters["cpu_curve_net_s"] = cpu_net / runs;
  state.counters["cpu_patches_s"] = (cpu_total - cpu_net) / runs;
  state.counters["cpu_ms_per_patch"] = 1e3 * cpu_total / runs / (n * m);
}

void BM_BicubicTorus(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), m = static_cast<int>(state.range(1));
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                    static_cast<std::size_t>(state.range(2)));
  const Torus t = torus(n, m);
  double total = 0, cpu_total = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    const biquartic::BiquarticBuild build = biquartic::build_bicubic(t.mesh, t.normals);
    total += seconds_since(start);
    cpu_total += cpu_seconds_since(cpu_start);
    benchmark::DoNotOptimize(build.patches.patches.data());
  }
  const double runs = static_cast<double>(state.iterations());
  state.counters["ms_per_patch"] = 1e3 * total / runs / (n * m);
  state.counters["cpu_ms_per_patch"] = 1e3 * cpu_total / runs / (n * m);
}

void tori(benchmark::internal::Benchmark* b) {
  for (const int threads : {1, 2})
    for (const auto& [n, m] : {std::pair{40, 25}, {125, 80}, {400, 250}}) b->Args({n, m, threads});
  b->ArgNames({"n", "m", "threads"})->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
}

BENCHMARK(BM_BiquarticTorus)->Apply(tori);
BENCHMARK(BM_BicubicTorus)->Apply(tori);

}  // namespace
