// Spline kernel speed: basis functions, curve evaluation, surface evaluation and partials.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "meshspline/bspline_curve.hpp"
#include "meshspline/bspline_surface.hpp"
#include "spline/basis.hpp"

namespace {

using namespace meshspline;

// Clamped knots on [0, 1] with `spans` uniform spans.
std::vector<double> uniform_knots(int degree, int spans) {
  std::vector<double> knots(static_cast<std::size_t>(degree), 0.0);
  for (int i = 0; i <= spans; ++i) knots.push_back(static_cast<double>(i) / spans);
  knots.insert(knots.end(), static_cast<std::size_t>(degree), 1.0);
  return knots;
}

std::vector<double> random_parameters() {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> inside(0.0, 1.0);
  std::vector<double> parameters(1024);
  for (double& t : parameters) t = inside(rng);
  return parameters;
}

BSplineSurface random_surface(int degree, int spans) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  const std::vector<double> knots = uniform_knots(degree, spans);
  const int count = static_cast<int>(knots.size()) - degree - 1;
  std::vector<Eigen::Vector3d> points(static_cast<std::size_t>(count * count));
  for (auto& point : points)
    point = Eigen::Vector3d(coordinate(rng), coordinate(rng), coordinate(rng));
  return BSplineSurface(degree, degree, knots, knots, count, count, points);
}

// Arguments: degree, spans. Runs evaluate(knots, degree, span, t) at pseudo-random t.
template <class Evaluate>
void run_basis_benchmark(benchmark::State& state, Evaluate evaluate) {
  const int degree = static_cast<int>(state.range(0));
  const std::vector<double> knots = uniform_knots(degree, static_cast<int>(state.range(1)));
  const std::vector<double> parameters = random_parameters();
  std::size_t i = 0;
  for (auto _ : state) {
    const double t = parameters[i++ % parameters.size()];
    const int span = spline::find_span(knots, degree, t);
    benchmark::DoNotOptimize(evaluate(knots, degree, span, t));
  }
}

void BM_BasisFunctions(benchmark::State& state) {
  run_basis_benchmark(state, [](const std::vector<double>& knots, int degree, int span, double t) {
    return spline::basis_functions(knots, degree, span, t);
  });
}

void BM_BasisDerivatives4(benchmark::State& state) {
  run_basis_benchmark(state, [](const std::vector<double>& knots, int degree, int span, double t) {
    return spline::basis_function_derivatives(knots, degree, span, t, 4);
  });
}

void BM_CurveEvaluate(benchmark::State& state) {
  const int degree = static_cast<int>(state.range(0));
  std::vector<double> knots = uniform_knots(degree, static_cast<int>(state.range(1)));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  std::vector<Eigen::Vector3d> points(knots.size() - static_cast<std::size_t>(degree) - 1);
  for (auto& point : points)
    point = Eigen::Vector3d(coordinate(rng), coordinate(rng), coordinate(rng));
  const Curve3 curve(degree, std::move(knots), std::move(points));
  const std::vector<double> parameters = random_parameters();
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(curve.evaluate(parameters[i++ % parameters.size()]));
}

// Runs evaluate(surface, u, v) at pseudo-random parameters.
template <class Evaluate>
void run_surface_benchmark(benchmark::State& state, Evaluate evaluate) {
  const BSplineSurface surface =
      random_surface(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const std::vector<double> parameters = random_parameters();
  std::size_t i = 0;
  for (auto _ : state) {
    const double u = parameters[i % parameters.size()];
    const double v = parameters[(i + 7) % parameters.size()];
    ++i;
    benchmark::DoNotOptimize(evaluate(surface, u, v));
  }
}

void BM_SurfaceEvaluate(benchmark::State& state) {
  run_surface_benchmark(state, [](const BSplineSurface& surface, double u, double v) {
    return surface.evaluate(u, v);
  });
}

void BM_SurfaceDerivatives22(benchmark::State& state) {
  run_surface_benchmark(state, [](const BSplineSurface& surface, double u, double v) {
    return surface.derivatives(u, v, 2, 2);
  });
}

void degrees_and_spans(benchmark::internal::Benchmark* benchmark) {
  for (int degree : {3, 6, 9}) {
    for (int spans : {1, 4, 16}) benchmark->Args({degree, spans});
  }
}

BENCHMARK(BM_BasisFunctions)->Apply(degrees_and_spans);
BENCHMARK(BM_BasisDerivatives4)->Apply(degrees_and_spans);
BENCHMARK(BM_CurveEvaluate)->Apply(degrees_and_spans);
BENCHMARK(BM_SurfaceEvaluate)->Apply(degrees_and_spans);
BENCHMARK(BM_SurfaceDerivatives22)->Apply(degrees_and_spans);

}  // namespace
