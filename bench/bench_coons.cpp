// Seed 000 G2 / G1 Coons construction on tori of n x m quads (1k, 10k, 100k), one thread: CPU
// time per stage (quadrangulation, vertices, edges, patches) and per patch, beside the paper's
// Table 1 (456 facets, G2, 14.29 s in C# on a 1.6 GHz laptop). CPU rather than wall time, so
// that the figures hold on a shared machine; oneTBB is held to one thread, since std::clock
// sums the CPU time of all threads.
// Two variants: every patch held (build_coons, as build_coons_surface), and streamed (the
// stages up to the edge data, then every patch made by coons_face and dropped, as the command
// does for .msp / .mspb); and the held g2 and g1 builds with the Coons interiors (--interior
// coons) beside the faired ones (the default). peak_rss_MB is the process's peak resident set
// (getrusage), so it includes the benchmarks run before: run one size and variant per process for
// it, e.g.
// --benchmark_filter='BM_CoonsTorus/g2_streamed/400/250'.
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <tbb/global_control.h>

#include <ctime>

#include "coons/coons_build.hpp"
#include "coons/quadrangulation.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/mesh_soup.hpp"
#include "torus_soup.hpp"

namespace {

using namespace meshspline;

double peak_rss_megabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024;  // kB on Linux
}

double cpu_seconds_since(std::clock_t start) {
  return static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
}

// CPU seconds summed over the runs.
struct StageSeconds {
  double quadrangulation = 0;
  double vertices = 0;
  double edges = 0;
  double faces = 0;
};

void set_counters(benchmark::State& state, const StageSeconds& seconds, int patches) {
  const double runs = static_cast<double>(state.iterations());
  state.counters["quadrangulation_s"] = seconds.quadrangulation / runs;
  state.counters["vertices_s"] = seconds.vertices / runs;
  state.counters["edges_s"] = seconds.edges / runs;
  state.counters["patches_s"] = seconds.faces / runs;
  state.counters["ms_per_patch"] =
      1e3 * (seconds.quadrangulation + seconds.vertices + seconds.edges + seconds.faces) / runs /
      patches;
  state.counters["peak_rss_MB"] = peak_rss_megabytes();
}

PolyMesh torus(int n, int m) {
  return PolyMesh(bench::torus_soup(n, m));
}

// Held: build_coons keeps every patch. Streamed: the stages up to the edge data, then each
// patch made by coons_face and dropped.
void BM_CoonsTorus(benchmark::State& state, coons::CoonsMethod method, bool streamed,
                   bool fair_interior) {
  const int n = static_cast<int>(state.range(0)), m = static_cast<int>(state.range(1));
  const PolyMesh mesh = torus(n, m);
  const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  coons::CoonsOptions options;
  options.method = method;
  options.fair_interior = fair_interior;
  StageSeconds seconds;
  for (auto _ : state) {
    std::clock_t start = std::clock();
    const coons::QuadMesh quads = coons::quadrangulate(mesh);
    seconds.quadrangulation += cpu_seconds_since(start);
    if (!streamed) {
      const coons::CoonsBuild build = coons::build_coons(quads, options);
      seconds.vertices += build.cpu_seconds.vertices;
      seconds.edges += build.cpu_seconds.edges;
      seconds.faces += build.cpu_seconds.faces;
      benchmark::DoNotOptimize(build.patches.patches.data());
      continue;
    }
    const coons::CoonsEdgeData data = coons::coons_edge_data(quads, options);
    seconds.vertices += data.cpu_seconds.vertices;
    seconds.edges += data.cpu_seconds.edges;
    start = std::clock();
    // One control point of each patch summed, so that no patch can be optimized away.
    double sum = 0;
    for (std::size_t f = 0; f < quads.mesh.num_faces(); ++f) {
      const coons::CoonsFace face = coons::coons_face(quads, data, FaceId(f));
      sum += face.patch.surface.control_points()[1].x();
    }
    benchmark::DoNotOptimize(sum);
    seconds.faces += cpu_seconds_since(start);
  }
  set_counters(state, seconds, n * m);
}

// 1k, 10k and 100k quads.
void tori(benchmark::internal::Benchmark* b) {
  b->Args({40, 25})->Args({125, 80})->Args({400, 250})->Iterations(1)->Unit(benchmark::kSecond);
}

BENCHMARK_CAPTURE(BM_CoonsTorus, g2, coons::CoonsMethod::g2, false, true)->Apply(tori);
BENCHMARK_CAPTURE(BM_CoonsTorus, g1, coons::CoonsMethod::g1, false, true)->Apply(tori);
BENCHMARK_CAPTURE(BM_CoonsTorus, g2_streamed, coons::CoonsMethod::g2, true, true)->Apply(tori);
BENCHMARK_CAPTURE(BM_CoonsTorus, g1_streamed, coons::CoonsMethod::g1, true, true)->Apply(tori);
BENCHMARK_CAPTURE(BM_CoonsTorus, g2_coons_interior, coons::CoonsMethod::g2, false, false)
    ->Apply(tori);
BENCHMARK_CAPTURE(BM_CoonsTorus, g1_coons_interior, coons::CoonsMethod::g1, false, false)
    ->Apply(tori);

}  // namespace
