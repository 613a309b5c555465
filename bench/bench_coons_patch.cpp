// Second-order Coons patch construction: the paper's cubic edge curves (Appendix E, patch
// degree (5, 5)), degree-9 single-span curves like seed 000's G (patch degree (9, 9)), and seed
// 000's G2 sides and patches on fixed tables (src/coons/g2_patch.hpp, degree (11, 11)); and on
// such a patch the faired interior (spline/interior_fairing.hpp) and the bending energy that
// decides whether it is kept (spline/bending_energy.hpp), as the edges stage computes them.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "coons/g2_patch.hpp"
#include "spline/appendix_e.hpp"
#include "spline/bending_energy.hpp"
#include "spline/coons_patch.hpp"
#include "spline/hermite.hpp"
#include "spline/interior_fairing.hpp"

namespace {

using namespace meshspline;
using namespace meshspline::spline;

Eigen::Vector3d random_point(std::mt19937& rng) {
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  return {coordinate(rng), coordinate(rng), coordinate(rng)};
}

Curve3 appendix_e_curve(std::mt19937& rng) {
  return bspline_from_end_jets<3>(random_point(rng), random_point(rng), random_point(rng),
                                  random_point(rng), random_point(rng), random_point(rng));
}

Curve3 degree_9_curve(std::mt19937& rng) {
  std::vector<Eigen::Vector3d> jet0, jet1;
  for (int j = 0; j < 5; ++j) {
    jet0.push_back(random_point(rng));
    jet1.push_back(random_point(rng));
  }
  return hermite_bezier<3>(jet0, jet1);
}

template <class MakeCurve>
CoonsBoundaryData random_data(MakeCurve make_curve) {
  std::mt19937 rng(1);
  CoonsBoundaryData data;
  for (CoonsSide* side : {&data.v0, &data.v1, &data.u0, &data.u1}) {
    *side = {make_curve(rng), make_curve(rng), make_curve(rng)};
  }
  return data;
}

void BM_CoonsPatchAppendixECurves(benchmark::State& state) {
  const CoonsBoundaryData data = random_data(appendix_e_curve);
  for (auto _ : state) benchmark::DoNotOptimize(coons_patch(data));
}
BENCHMARK(BM_CoonsPatchAppendixECurves);

void BM_CoonsPatchDegree9Curves(benchmark::State& state) {
  const CoonsBoundaryData data = random_data(degree_9_curve);
  for (auto _ : state) benchmark::DoNotOptimize(coons_patch(data));
}
BENCHMARK(BM_CoonsPatchDegree9Curves);

void BM_CoonsCornerMismatches(benchmark::State& state) {
  const CoonsBoundaryData data = random_data(degree_9_curve);
  for (auto _ : state) benchmark::DoNotOptimize(coons_corner_mismatches(data));
}
BENCHMARK(BM_CoonsCornerMismatches);

}  // namespace

namespace {

// Seed 000's G2 side (Sec. 6.7 on fixed tables) and patch from it (src/coons/g2_patch.hpp).
meshspline::coons::EdgeEnd random_end(std::mt19937& rng) {
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  meshspline::coons::EdgeEnd end;
  for (auto* jet : {&end.spanning, &end.normal_cross, &end.second_normal_cross}) {
    for (Eigen::Vector3d& v : *jet) v = {value(rng), value(rng), value(rng)};
  }
  for (auto* jet : {&end.p, &end.q, &end.r, &end.s, &end.a, &end.b, &end.c, &end.d}) {
    for (double& v : *jet) v = value(rng);
  }
  return end;
}

void BM_G2LeftSide(benchmark::State& state) {
  std::mt19937 rng(3);
  const meshspline::coons::EdgeEnd tail = random_end(rng), head = random_end(rng);
  for (auto _ : state) benchmark::DoNotOptimize(meshspline::coons::g2_left_side(tail, head));
}
BENCHMARK(BM_G2LeftSide);

void BM_G2CoonsPatch(benchmark::State& state) {
  std::mt19937 rng(4);
  std::array<meshspline::coons::G2Side, 4> sides;
  for (auto& side : sides) side = meshspline::coons::g2_left_side(random_end(rng), random_end(rng));
  for (auto _ : state) benchmark::DoNotOptimize(meshspline::coons::g2_coons_patch(sides));
}
BENCHMARK(BM_G2CoonsPatch);

meshspline::BSplineSurface random_g2_patch() {
  std::mt19937 rng(4);
  std::array<meshspline::coons::G2Side, 4> sides;
  for (auto& side : sides) side = meshspline::coons::g2_left_side(random_end(rng), random_end(rng));
  return meshspline::coons::g2_coons_patch(sides).surface;
}

void BM_G2FairedInterior(benchmark::State& state) {
  const meshspline::BSplineSurface patch = random_g2_patch();
  benchmark::DoNotOptimize(faired_interior(patch, 3));  // the map, made once
  for (auto _ : state) benchmark::DoNotOptimize(faired_interior(patch, 3));
}
BENCHMARK(BM_G2FairedInterior);

void BM_G2BendingEnergy(benchmark::State& state) {
  const meshspline::BSplineSurface patch = random_g2_patch();
  for (auto _ : state) benchmark::DoNotOptimize(bending_energy(patch, 6));
}
BENCHMARK(BM_G2BendingEnergy);

}  // namespace
