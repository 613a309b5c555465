// Seed 000 G2 / G1 Coons construction on tori of n x m quads (1k, 10k, 100k), one thread: CPU
// time per stage (quadrangulation, vertices, edges, patches) and per patch, beside the paper's
// Table 1 (456 facets, G2, 14.29 s in C# on a 1.6 GHz laptop). CPU rather than wall time, so
// that the figures hold on a shared machine; oneTBB is held to one thread, since std::clock
// sums the CPU time of all threads.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <cmath>
#include <ctime>
#include <numbers>

#include "coons/coons_build.hpp"
#include "coons/quadrangulation.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/mesh_soup.hpp"

namespace {

using namespace meshspline;

PolyMesh torus(int n, int m) {
  PolygonSoup soup;
  const double R = 2.0, r = 1.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      const double u = 2 * std::numbers::pi * i / n, v = 2 * std::numbers::pi * j / m;
      soup.positions.emplace_back((R + r * std::cos(v)) * std::cos(u),
                                  (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
    }
  }
  const auto id = [&](int i, int j) { return VertexId((i % n) * m + (j % m)); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
      soup.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return PolyMesh(soup);
}

void BM_CoonsTorus(benchmark::State& state, coons::CoonsMethod method) {
  const int n = static_cast<int>(state.range(0)), m = static_cast<int>(state.range(1));
  const PolyMesh mesh = torus(n, m);
  const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  coons::CoonsOptions options;
  options.method = method;
  double quadrangulation = 0, vertices = 0, edges = 0, faces = 0;
  for (auto _ : state) {
    const std::clock_t start = std::clock();
    const coons::QuadMesh quads = coons::quadrangulate(mesh);
    quadrangulation += static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    const coons::CoonsBuild build = coons::build_coons(quads, options);
    vertices += build.cpu_seconds.vertices;
    edges += build.cpu_seconds.edges;
    faces += build.cpu_seconds.faces;
    benchmark::DoNotOptimize(build.patches.patches.data());
  }
  const double runs = static_cast<double>(state.iterations());
  state.counters["quadrangulation_s"] = quadrangulation / runs;
  state.counters["vertices_s"] = vertices / runs;
  state.counters["edges_s"] = edges / runs;
  state.counters["patches_s"] = faces / runs;
  state.counters["ms_per_patch"] =
      1e3 * (quadrangulation + vertices + edges + faces) / runs / (n * m);
}

BENCHMARK_CAPTURE(BM_CoonsTorus, g2, coons::CoonsMethod::g2)
    ->Args({40, 25})
    ->Args({125, 80})
    ->Args({400, 250})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(BM_CoonsTorus, g1, coons::CoonsMethod::g1)
    ->Args({40, 25})
    ->Args({125, 80})
    ->Args({400, 250})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace
