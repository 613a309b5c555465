// Per-vertex cost of the seed 000 vertex stages (src/coons): frame (Sec. 4), jets with the G2
// adjustment (Eq. 11-12, Sec. 3.6), end conditions (Sec. 6.1-6.4) and the twist compatibility
// systems (Sec. 6.5-6.6), on a valence-n vertex of a smooth surface.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "coons/edge_end_conditions.hpp"
#include "coons/g2_vertex_condition.hpp"
#include "coons/vertex_frame.hpp"
#include "coons/vertex_jets.hpp"

namespace {

using namespace meshspline::coons;
using Eigen::Vector3d;

// A star on the unit sphere: n neighbours at distance 0.1, with neighbour tangents projected
// with the sphere normals (as a mesh adapter would supply them).
struct SphereVertex {
  VertexStar star;
  std::vector<SectorNeighbourTangents> sectors;

  explicit SphereVertex(int n) {
    const Vector3d p = Vector3d(0.3, -0.5, 0.8).normalized();
    const Vector3d e1 = p.unitOrthogonal(), e2 = p.cross(e1);
    const auto on_sphere = [&](double angle, double distance) {
      return Vector3d(std::cos(distance) * p +
                      std::sin(distance) * (std::cos(angle) * e1 + std::sin(angle) * e2));
    };
    star = {p, {}, std::nullopt};
    for (int i = 0; i < n; ++i)
      star.neighbours.push_back(on_sphere(2 * std::numbers::pi * i / n, 0.1));
    const auto tangent_at = [](const Vector3d& a, const Vector3d& b) {
      return Vector3d((b - a) - (b - a).dot(a) * a);
    };
    for (int i = 0; i < n; ++i) {
      const Vector3d& vi = star.neighbours[i];
      const Vector3d& vj = star.neighbours[(i + 1) % n];
      const Vector3d d = (vi + vj - p).normalized();
      sectors.push_back({tangent_at(vj, d), tangent_at(vi, d)});
    }
  }
};

std::vector<EdgeEnd> with_proposals(std::vector<EdgeEnd> ends) {
  for (EdgeEnd& e : ends) {
    e.spanning[3] = e.spanning[4] = e.normal_cross[3] = Vector3d(0.01, 0.02, 0.03);
    for (ScalarEndJet* f : {&e.p, &e.q, &e.r, &e.s, &e.a, &e.b, &e.c, &e.d}) (*f)[2] = 0.0;
  }
  return ends;
}

void BM_CoonsVertexFrameAndJets(benchmark::State& state) {
  const SphereVertex vertex(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const VertexFrame frame = vertex_frame(vertex.star, {});
    benchmark::DoNotOptimize(
        adjust_to_g2(estimate_vertex_jets(vertex.star, frame, vertex.sectors)));
  }
}
BENCHMARK(BM_CoonsVertexFrameAndJets)->Arg(3)->Arg(4)->Arg(6)->Arg(12);

void BM_CoonsFirstOrderEndConditions(benchmark::State& state) {
  const SphereVertex vertex(static_cast<int>(state.range(0)));
  const VertexFrame frame = vertex_frame(vertex.star, {});
  const VertexJets jets = adjust_to_g2(estimate_vertex_jets(vertex.star, frame, vertex.sectors));
  for (auto _ : state) benchmark::DoNotOptimize(first_order_end_conditions(jets));
}
BENCHMARK(BM_CoonsFirstOrderEndConditions)->Arg(3)->Arg(4)->Arg(6)->Arg(12);

void BM_CoonsTwistCompatibility(benchmark::State& state) {
  const SphereVertex vertex(static_cast<int>(state.range(0)));
  const VertexFrame frame = vertex_frame(vertex.star, {});
  const VertexJets jets = adjust_to_g2(estimate_vertex_jets(vertex.star, frame, vertex.sectors));
  const std::vector<EdgeEnd> ends = with_proposals(first_order_end_conditions(jets));
  for (auto _ : state) benchmark::DoNotOptimize(twist_compatibility(jets, ends));
}
BENCHMARK(BM_CoonsTwistCompatibility)->Arg(3)->Arg(4)->Arg(6)->Arg(12);

}  // namespace
