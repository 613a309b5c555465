// Clough-Tocher height fields on Franke's function F1 with N = 1e3, 1e4, 1e5 random sites:
// build (Delaunay + gradient estimation + the 19 coefficients per triangle + the thin-plate
// energy, as `build --method ct` does; and Delaunay + gradients alone) and evaluation (value and
// gradient) at 1e6 random points, with max and RMS error as counters, over all points in the convex
// hull and over those in [0.1, 0.9]^2 (away from the hull's sliver triangles). The builds run
// on 1 thread (timed in CPU time) and on 2 (oneTBB, timed in wall time: CPU time would add up
// both threads); the second argument is the thread count. The points come from splitmix64 with
// fixed seeds so that bench/bench_clough_tocher_scipy.py gives scipy the very same ones.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

#include "meshspline/clough_tocher_build.hpp"
#include "meshspline/clough_tocher_gradients.hpp"
#include "meshspline/clough_tocher_triangulation.hpp"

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

tbb::global_control threads(const benchmark::State& state) {
  return tbb::global_control(tbb::global_control::max_allowed_parallelism,
                             static_cast<std::size_t>(state.range(1)));
}

// N = 1e3, 1e4, 1e5 sites on 1 thread in CPU time, and on 2 threads in wall time.
void build_arguments(benchmark::internal::Benchmark* b) {
  b->ArgsProduct({{1000, 10000, 100000}, {1}})->Unit(benchmark::kMillisecond);
}
void two_thread_arguments(benchmark::internal::Benchmark* b) {
  b->ArgsProduct({{1000, 10000, 100000}, {2}})->UseRealTime()->Unit(benchmark::kMillisecond);
}

void BM_CloughTocherBuild(benchmark::State& state) {
  const auto limit = threads(state);
  const std::vector<Eigen::Vector3d> sites = franke_sites(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    auto built = build_height_field(sites, TriangulationMethod::kDelaunay);
    benchmark::DoNotOptimize(built.interpolant.net(0));
  }
}
BENCHMARK(BM_CloughTocherBuild)->Apply(build_arguments);
BENCHMARK(BM_CloughTocherBuild)->Apply(two_thread_arguments);

// The part of the build that scipy's CloughTocher2DInterpolator constructor also does:
// Delaunay and the gradients (scipy computes the coefficients at every evaluated point, and no
// energy).
void BM_CloughTocherDelaunayAndGradients(benchmark::State& state) {
  const auto limit = threads(state);
  const std::vector<Eigen::Vector3d> sites = franke_sites(static_cast<int>(state.range(0)));
  std::vector<Eigen::Vector2d> xy;
  std::vector<double> values;
  for (const auto& p : sites) xy.emplace_back(p.x(), p.y()), values.push_back(p.z());
  for (auto _ : state) {
    std::vector<Triangle> delaunay;
    std::vector<Eigen::Vector2d> gradients;
    tbb::parallel_invoke([&] { delaunay = delaunay_triangulation(xy); },
                         [&] { gradients = estimate_gradients(xy, values); });
    benchmark::DoNotOptimize(gradients.data());
    benchmark::DoNotOptimize(delaunay.data());
  }
}
BENCHMARK(BM_CloughTocherDelaunayAndGradients)->Apply(build_arguments);
BENCHMARK(BM_CloughTocherDelaunayAndGradients)->Apply(two_thread_arguments);

// The build's stages one by one, on 1 thread (CPU time): Delaunay; the gradient estimate (which
// the build runs beside Delaunay); the interpolant (the 19 coefficients of every triangle) with
// its thin-plate energy.
std::vector<Eigen::Vector2d> franke_xy(int n, std::vector<double>& values) {
  std::vector<Eigen::Vector2d> xy;
  for (const auto& p : franke_sites(n)) xy.emplace_back(p.x(), p.y()), values.push_back(p.z());
  return xy;
}

void BM_CloughTocherDelaunay(benchmark::State& state) {
  const auto limit = threads(state);
  std::vector<double> values;
  const std::vector<Eigen::Vector2d> xy = franke_xy(static_cast<int>(state.range(0)), values);
  for (auto _ : state) benchmark::DoNotOptimize(delaunay_triangulation(xy).data());
}
BENCHMARK(BM_CloughTocherDelaunay)->Apply(build_arguments);

void BM_CloughTocherGradients(benchmark::State& state) {
  const auto limit = threads(state);
  std::vector<double> values;
  const std::vector<Eigen::Vector2d> xy = franke_xy(static_cast<int>(state.range(0)), values);
  for (auto _ : state) benchmark::DoNotOptimize(estimate_gradients(xy, values).data());
}
BENCHMARK(BM_CloughTocherGradients)->Apply(build_arguments);

void BM_CloughTocherInterpolantAndEnergy(benchmark::State& state) {
  const auto limit = threads(state);
  std::vector<double> values;
  const std::vector<Eigen::Vector2d> xy = franke_xy(static_cast<int>(state.range(0)), values);
  const std::vector<Triangle> triangles = delaunay_triangulation(xy);
  std::vector<Eigen::Vector3d> gradients;
  for (const auto& g : estimate_gradients(xy, values)) gradients.emplace_back(g.x(), g.y(), 0.0);
  std::vector<Eigen::Vector3d> lifted;
  for (const auto& p : xy) lifted.emplace_back(p.x(), p.y(), 0.0);
  for (auto _ : state) {
    const ScalarInterpolant field(lifted, values, gradients, triangles);
    benchmark::DoNotOptimize(field.energy());
  }
}
BENCHMARK(BM_CloughTocherInterpolantAndEnergy)->Apply(build_arguments);

// Max and RMS of |s - F1| over the query points in s's triangles, and over those in
// [0.1, 0.9]^2; evaluates the gradient too.
struct Errors {
  double max = 0.0, squared = 0.0, inner_max = 0.0, inner_squared = 0.0;
  int inside = 0, inner = 0;
};
Errors errors(const ScalarInterpolant& s, const std::vector<Eigen::Vector2d>& queries) {
  const HeightFieldLocator locator(s);  // part of evaluation: scipy builds its own at construction
  Errors r;
  for (const auto& x : queries) {
    const auto l = locator.locate(x);
    if (!l) continue;
    const double value = s.value(l->triangle, l->barycentric);
    benchmark::DoNotOptimize(s.gradient(l->triangle, l->barycentric));
    const double e = std::abs(value - franke(x.x(), x.y()));
    r.max = std::max(r.max, e), r.squared += e * e, ++r.inside;
    if (x.minCoeff() >= 0.1 && x.maxCoeff() <= 0.9)
      r.inner_max = std::max(r.inner_max, e), r.inner_squared += e * e, ++r.inner;
  }
  return r;
}
// Max of |s - F1| at 65 evenly spaced points of every boundary edge (an edge of one triangle
// only): on an edge every Clough-Tocher interpolant is the cubic Hermite curve of the end
// values and edge derivatives, and along the long edges of the hull's slivers this is where
// the error is largest; random query points come within 1e-6 of such an edge or not.
double hull_edge_max_error(const ScalarInterpolant& s) {
  std::map<std::pair<int, int>, int> uses;
  for (const Triangle& t : s.triangles())
    for (int k = 0; k < 3; ++k) ++uses[std::minmax(t[k], t[(k + 1) % 3])];
  double worst = 0.0;
  for (std::size_t t = 0; t < s.triangles().size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const Triangle& v = s.triangles()[t];
      if (uses.at(std::minmax(v[k], v[(k + 1) % 3])) != 1) continue;
      for (int i = 0; i <= 64; ++i) {
        Eigen::Vector3d l = Eigen::Vector3d::Zero();
        l[k] = 1.0 - i / 64.0, l[(k + 1) % 3] = i / 64.0;
        const Eigen::Vector3d x =
            l[k] * s.sites()[v[k]] + l[(k + 1) % 3] * s.sites()[v[(k + 1) % 3]];
        worst = std::max(worst, std::abs(s.value(t, l) - franke(x.x(), x.y())));
      }
    }
  return worst;
}

// Times the evaluation at the query points and records the errors as counters.
void evaluate(benchmark::State& state, const ScalarInterpolant& s) {
  const std::vector<Eigen::Vector2d> queries = uniform_points(kQuerySeed, kQueries);
  Errors e;
  for (auto _ : state) e = errors(s, queries);
  state.counters["hull_edge_max_error"] = hull_edge_max_error(s);
  state.counters["max_error"] = e.max;
  state.counters["rms_error"] = std::sqrt(e.squared / e.inside);
  state.counters["inside"] = e.inside;
  state.counters["inner_max_error"] = e.inner_max;
  state.counters["inner_rms_error"] = std::sqrt(e.inner_squared / e.inner);
}

void BM_CloughTocherEvaluate(benchmark::State& state) {
  const auto built = build_height_field(franke_sites(static_cast<int>(state.range(0))),
                                        TriangulationMethod::kDelaunay);
  evaluate(state, built.interpolant);
}
BENCHMARK(BM_CloughTocherEvaluate)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond);

// The gradient of F1.
Eigen::Vector2d franke_gradient(double x, double y) {
  const double e1 = 0.75 * std::exp(-(std::pow(9 * x - 2, 2) + std::pow(9 * y - 2, 2)) / 4);
  const double e2 = 0.75 * std::exp(-std::pow(9 * x + 1, 2) / 49 - (9 * y + 1) / 10);
  const double e3 = 0.5 * std::exp(-(std::pow(9 * x - 7, 2) + std::pow(9 * y - 3, 2)) / 4);
  const double e4 = -0.2 * std::exp(-std::pow(9 * x - 4, 2) - std::pow(9 * y - 7, 2));
  return {-4.5 * (9 * x - 2) * e1 - 18 * (9 * x + 1) / 49 * e2 - 4.5 * (9 * x - 7) * e3 -
              18 * (9 * x - 4) * e4,
          -4.5 * (9 * y - 2) * e1 - 0.9 * e2 - 4.5 * (9 * y - 3) * e3 - 18 * (9 * y - 7) * e4};
}

// The same sites with F1's exact gradients instead of estimated ones: how much of the error
// is the estimator's, how much the triangulation's.
void BM_CloughTocherExactGradients(benchmark::State& state) {
  std::vector<Eigen::Vector2d> sites = uniform_points(kSiteSeed, static_cast<int>(state.range(0)));
  std::vector<double> values;
  std::vector<Eigen::Vector2d> gradients;
  for (const auto& p : sites)
    values.push_back(franke(p.x(), p.y())), gradients.push_back(franke_gradient(p.x(), p.y()));
  const auto built =
      build_height_field(sites, values, gradients, TriangulationMethod::kDelaunay, {}, "exact");
  evaluate(state, built.interpolant);
}
BENCHMARK(BM_CloughTocherExactGradients)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
