// Clough-Tocher height fields on Franke's function F1 with N = 1e3, 1e4, 1e5 random sites:
// build (Delaunay + gradient estimation + split) and evaluation (value and gradient) at 1e6
// random points, with max and RMS error as counters. The points come from splitmix64 with
// fixed seeds so that bench/bench_clough_tocher_scipy.py gives scipy the very same ones.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "meshspline/clough_tocher_build.hpp"

namespace {

using namespace meshspline::clough_tocher;

constexpr std::uint64_t kSiteSeed = 20260101;
constexpr std::uint64_t kQuerySeed = 20260102;
constexpr int kQueries = 1000000;

double franke(double x, double y) {
  return 0.75 * std::exp(-(std::pow(9 * x - 2, 2) + std::pow(9 * y - 2, 2)) / 4) +
         0.75 * std::exp(-std::pow(9 * x + 1, 2) / 49 - (9 * y + 1) / 10) +
         0.5 * std::exp(-(std::pow(9 * x - 7, 2) + std::pow(9 * y - 3, 2)) / 4) -
         0.2 * std::exp(-std::pow(9 * x - 4, 2) - std::pow(9 * y - 7, 2));
}

// n uniform points of [0, 1]^2: coordinate k is splitmix64 output k of the seed, top 53 bits.
std::vector<Eigen::Vector2d> uniform_points(std::uint64_t seed, int n) {
  std::vector<Eigen::Vector2d> points(static_cast<std::size_t>(n));
  std::uint64_t state = seed;
  auto next = [&state] {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  };
  for (auto& p : points) p.x() = next(), p.y() = next();
  return points;
}

std::vector<Eigen::Vector3d> franke_sites(int n) {
  std::vector<Eigen::Vector3d> sites;
  for (const auto& p : uniform_points(kSiteSeed, n))
    sites.emplace_back(p.x(), p.y(), franke(p.x(), p.y()));
  return sites;
}

void BM_CloughTocherBuild(benchmark::State& state) {
  const std::vector<Eigen::Vector3d> sites = franke_sites(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    auto built = build_height_field(sites, TriangulationMethod::kDelaunay);
    benchmark::DoNotOptimize(built.interpolant.net(0));
  }
}
BENCHMARK(BM_CloughTocherBuild)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_CloughTocherEvaluate(benchmark::State& state) {
  const auto built = build_height_field(franke_sites(static_cast<int>(state.range(0))),
                                        TriangulationMethod::kDelaunay);
  const ScalarInterpolant& s = built.interpolant;
  const std::vector<Eigen::Vector2d> queries = uniform_points(kQuerySeed, kQueries);
  double max_error = 0.0, squared = 0.0;
  int inside = 0;
  for (auto _ : state) {
    const HeightFieldLocator locator(
        s);  // part of evaluation: scipy builds its own at construction
    max_error = 0.0, squared = 0.0, inside = 0;
    for (const auto& x : queries) {
      const auto l = locator.locate(x);
      if (!l) continue;
      const double value = s.value(l->triangle, l->barycentric);
      benchmark::DoNotOptimize(s.gradient(l->triangle, l->barycentric));
      const double e = std::abs(value - franke(x.x(), x.y()));
      max_error = std::max(max_error, e), squared += e * e, ++inside;
    }
  }
  state.counters["max_error"] = max_error;
  state.counters["rms_error"] = std::sqrt(squared / inside);
  state.counters["inside"] = inside;
}
BENCHMARK(BM_CloughTocherEvaluate)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond);

}  // namespace
