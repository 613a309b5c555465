// Mesh to samples, OpenSubdiv beside meshspline in one process: k x k samples per face with the
// point and its first partials (k = 16 by default), on one thread.
// - OpenSubdiv 3.5 Far (Debian libosd-dev), as its far_tutorial_6 evaluates a limit surface:
//   adaptive refinement to isolation level 3, a patch table with Gregory-basis end caps, the
//   refined and local points computed, then per sample PatchMap::FindPatch, EvaluateBasis and the
//   weighted sum of the patch's points. Single precision, as the tutorial (its local-point
//   stencils are float).
// - meshspline: the g2 build (every patch held) and sample_grid(patches, k, 1), double
//   precision, and the same from the streamed source (each patch made when sampled and dropped).
// Meshes: the n x m quad torus and the same torus with each quad cut into two triangles and each
// triangle into three quads (valence 3 at every triangle centre, 6 at the torus's vertices:
// most patches touch an extraordinary vertex). Counters: setup_s (to the patches: refinement
// and patch table, or the build), eval_s, samples_per_s of the evaluation alone; wall seconds.
// bench/bench_vs_opensubdiv runs the pairs and prints the ratios.
#include <benchmark/benchmark.h>
#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTable.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>
#include <tbb/global_control.h>

#include <chrono>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "meshspline/coons.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/surface_samples.hpp"
#include "torus_soup.hpp"

namespace {

using namespace meshspline;
namespace osd = OpenSubdiv::OPENSUBDIV_VERSION;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The torus cut into triangles (along one diagonal of each quad), each triangle into three quads
// through its centre and the midpoints of its sides.
PolygonSoup extraordinary_torus(int n, int m) {
  const PolygonSoup torus = bench::torus_soup(n, m);
  PolygonSoup soup;
  soup.positions = torus.positions;
  std::map<std::pair<std::uint32_t, std::uint32_t>, VertexId> midpoints;
  const auto midpoint = [&](VertexId a, VertexId b) {
    const auto key = std::minmax(a.value, b.value);
    const auto [at, added] = midpoints.try_emplace(key, VertexId(soup.positions.size()));
    if (added)
      soup.positions.push_back(0.5 * (soup.positions[a.index()] + soup.positions[b.index()]));
    return at->second;
  };
  for (const std::vector<VertexId>& quad : torus.faces) {
    for (const std::array<VertexId, 3> t :
         {std::array{quad[0], quad[1], quad[2]}, std::array{quad[0], quad[2], quad[3]}}) {
      const VertexId centre(soup.positions.size());
      soup.positions.push_back((soup.positions[t[0].index()] + soup.positions[t[1].index()] +
                                soup.positions[t[2].index()]) /
                               3.0);
      for (int k = 0; k < 3; ++k) {
        soup.faces.push_back(
            {t[k], midpoint(t[k], t[(k + 1) % 3]), centre, midpoint(t[(k + 2) % 3], t[k])});
      }
    }
  }
  return soup;
}

PolygonSoup mesh_of(int kind, int n, int m) {
  return kind == 0 ? bench::torus_soup(n, m) : extraordinary_torus(n, m);
}

struct Point {
  float p[3];
  void Clear() { p[0] = p[1] = p[2] = 0.0f; }
  void AddWithWeight(const Point& src, float weight) {
    for (int c = 0; c < 3; ++c) p[c] += weight * src.p[c];
  }
};

void set_counters(benchmark::State& state, double setup, double eval, std::size_t samples) {
  const double runs = static_cast<double>(state.iterations());
  state.counters["setup_s"] = setup / runs;
  state.counters["eval_s"] = eval / runs;
  state.counters["samples_per_s"] = static_cast<double>(samples) * runs / eval;
}

// range(0): 0 torus, 1 extraordinary torus; range(1), range(2): n, m; range(3): k.
void BM_OpenSubdivFar(benchmark::State& state) {
  const PolygonSoup soup =
      mesh_of(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
              static_cast<int>(state.range(2)));
  const int k = static_cast<int>(state.range(3));
  std::vector<int> sizes(soup.faces.size(), 4), indices;
  for (const std::vector<VertexId>& face : soup.faces)
    for (const VertexId v : face) indices.push_back(static_cast<int>(v.value));
  std::vector<Point> base(soup.positions.size());
  for (std::size_t v = 0; v < base.size(); ++v)
    for (int c = 0; c < 3; ++c) base[v].p[c] = static_cast<float>(soup.positions[v][c]);
  double setup = 0, eval = 0;
  std::size_t samples = 0;
  for (auto _ : state) {
    Clock::time_point start = Clock::now();
    osd::Far::TopologyDescriptor descriptor;
    descriptor.numVertices = static_cast<int>(soup.positions.size());
    descriptor.numFaces = static_cast<int>(soup.faces.size());
    descriptor.numVertsPerFace = sizes.data();
    descriptor.vertIndicesPerFace = indices.data();
    using Factory = osd::Far::TopologyRefinerFactory<osd::Far::TopologyDescriptor>;
    osd::Sdc::Options scheme;
    scheme.SetVtxBoundaryInterpolation(osd::Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
    std::unique_ptr<osd::Far::TopologyRefiner> refiner(
        Factory::Create(descriptor, Factory::Options(osd::Sdc::SCHEME_CATMARK, scheme)));
    osd::Far::PatchTableFactory::Options options(3);
    options.SetEndCapType(osd::Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS);
    refiner->RefineAdaptive(options.GetRefineAdaptiveOptions());
    std::unique_ptr<osd::Far::PatchTable> table(
        osd::Far::PatchTableFactory::Create(*refiner, options));
    const int refined = refiner->GetNumVerticesTotal();
    std::vector<Point> points(static_cast<std::size_t>(refined + table->GetNumLocalPoints()));
    std::copy(base.begin(), base.end(), points.begin());
    osd::Far::PrimvarRefiner primvar(*refiner);
    Point* source = points.data();
    for (int level = 1; level <= refiner->GetMaxLevel(); ++level) {
      Point* target = source + refiner->GetLevel(level - 1).GetNumVertices();
      primvar.Interpolate(level, source, target);
      source = target;
    }
    table->ComputeLocalPointValues(points.data(), points.data() + refined);
    const osd::Far::PatchMap map(*table);
    setup += seconds_since(start);

    start = Clock::now();
    std::vector<Point> out(soup.faces.size() * static_cast<std::size_t>(k * k) * 3);
    float wp[20], wu[20], wv[20];
    std::size_t at = 0;
    for (int f = 0; f < static_cast<int>(soup.faces.size()); ++f) {
      for (int i = 0; i < k; ++i) {
        for (int j = 0; j < k; ++j) {
          const float s = static_cast<float>(i) / (k - 1), t = static_cast<float>(j) / (k - 1);
          const auto* handle = map.FindPatch(f, s, t);
          table->EvaluateBasis(*handle, s, t, wp, wu, wv);
          const osd::Far::ConstIndexArray cvs = table->GetPatchVertices(*handle);
          Point& p = out[at++];
          Point& du = out[at++];
          Point& dv = out[at++];
          p.Clear();
          du.Clear();
          dv.Clear();
          for (int c = 0; c < cvs.size(); ++c) {
            p.AddWithWeight(points[cvs[c]], wp[c]);
            du.AddWithWeight(points[cvs[c]], wu[c]);
            dv.AddWithWeight(points[cvs[c]], wv[c]);
          }
        }
      }
    }
    benchmark::DoNotOptimize(out.data());
    eval += seconds_since(start);
    samples = out.size() / 3;
  }
  set_counters(state, setup, eval, samples);
}

// range as BM_OpenSubdivFar; range(4): 0 every patch held, 1 streamed.
void BM_MeshsplineG2(benchmark::State& state) {
  const PolyMesh mesh(mesh_of(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                              static_cast<int>(state.range(2))));
  const int k = static_cast<int>(state.range(3));
  const bool streamed = state.range(4) == 1;
  const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  double setup = 0, eval = 0;
  std::size_t samples = 0;
  for (auto _ : state) {
    Clock::time_point start = Clock::now();
    if (streamed) {
      const CoonsSource source = build_coons_source(mesh);
      setup += seconds_since(start);
      start = Clock::now();
      const SurfaceSamples s = sample_grid(*source.patches, k, 1);
      benchmark::DoNotOptimize(s.point.data());
      eval += seconds_since(start);
      samples = s.size();
    } else {
      const CoonsSurface surface = build_coons_surface(mesh);
      setup += seconds_since(start);
      start = Clock::now();
      const SurfaceSamples s = sample_grid(PatchSetSource(surface.patches), k, 1);
      benchmark::DoNotOptimize(s.point.data());
      eval += seconds_since(start);
      samples = s.size();
    }
  }
  set_counters(state, setup, eval, samples);
}

// Evaluation alone, repeated on one held build: range as BM_OpenSubdivFar, range(4) the
// oneTBB threads of the evaluation (the build on all).
void BM_MeshsplineSampleGrid(benchmark::State& state) {
  const PolyMesh mesh(mesh_of(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                              static_cast<int>(state.range(2))));
  const int k = static_cast<int>(state.range(3));
  const CoonsSurface surface = build_coons_surface(mesh);
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                    static_cast<std::size_t>(state.range(4)));
  const PatchSetSource source(surface.patches);
  std::size_t samples = 0;
  for (auto _ : state) {
    const SurfaceSamples s = sample_grid(source, k, 1);
    benchmark::DoNotOptimize(s.point.data());
    samples += s.size();
  }
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsRate);
}

// 10k and 100k quads of each mesh (the extraordinary torus has 6 n m quads), k = 16.
void far_meshes(benchmark::internal::Benchmark* b) {
  b->Args({0, 125, 80, 16})
      ->Args({0, 400, 250, 16})
      ->Args({1, 51, 33, 16})
      ->Args({1, 163, 102, 16});
  b->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
}

void g2_meshes(benchmark::internal::Benchmark* b) {
  for (const int streamed : {0, 1}) {
    b->Args({0, 125, 80, 16, streamed})->Args({0, 400, 250, 16, streamed});
    b->Args({1, 51, 33, 16, streamed})->Args({1, 163, 102, 16, streamed});
  }
  b->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
}

BENCHMARK(BM_OpenSubdivFar)->Apply(far_meshes);
BENCHMARK(BM_MeshsplineG2)->Apply(g2_meshes);
BENCHMARK(BM_MeshsplineSampleGrid)
    ->Args({0, 125, 80, 16, 1})
    ->Args({0, 125, 80, 16, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
