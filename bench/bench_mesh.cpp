// Mesh layer speed on a torus of n x m quads with exact normals (v//vn), written to a temporary
// OBJ once: reading, validation, halfedge construction and normal estimation.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "meshspline/mesh.hpp"
#include "meshspline/mesh_normals.hpp"
#include "meshspline/mesh_report.hpp"
#include "meshspline/mesh_soup.hpp"

namespace {

using namespace meshspline;

std::filesystem::path torus_obj(int n, int m) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("meshspline_bench_torus_" + std::to_string(n) + "x" + std::to_string(m) + ".obj");
  if (std::filesystem::exists(path)) return path;
  std::ofstream out(path);
  out.precision(17);
  const double R = 2.0, r = 1.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      const double u = 2 * std::numbers::pi * i / n, v = 2 * std::numbers::pi * j / m;
      out << "v " << (R + r * std::cos(v)) * std::cos(u) << ' '
          << (R + r * std::cos(v)) * std::sin(u) << ' ' << r * std::sin(v) << '\n';
      out << "vn " << std::cos(v) * std::cos(u) << ' ' << std::cos(v) * std::sin(u) << ' '
          << std::sin(v) << '\n';
    }
  }
  auto id = [&](int i, int j) { return (i % n) * m + (j % m) + 1; };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      out << "f";
      for (int k : {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)})
        out << ' ' << k << "//" << k;
      out << '\n';
    }
  }
  return path;
}

void BM_ReadObj(benchmark::State& state) {
  const auto path = torus_obj(400, 250);
  for (auto _ : state) benchmark::DoNotOptimize(read_polygon_soup(path));
}
BENCHMARK(BM_ReadObj)->Unit(benchmark::kMillisecond);

void BM_Validate(benchmark::State& state) {
  const PolygonSoup soup = read_polygon_soup(torus_obj(400, 250));
  for (auto _ : state) benchmark::DoNotOptimize(validate(soup));
}
BENCHMARK(BM_Validate)->Unit(benchmark::kMillisecond);

void BM_BuildPolyMesh(benchmark::State& state) {
  const PolygonSoup soup = read_polygon_soup(torus_obj(400, 250));
  for (auto _ : state) benchmark::DoNotOptimize(PolyMesh(soup));
}
BENCHMARK(BM_BuildPolyMesh)->Unit(benchmark::kMillisecond);

void BM_EstimatedNormals(benchmark::State& state) {
  const PolyMesh mesh(read_polygon_soup(torus_obj(400, 250)));
  for (auto _ : state) benchmark::DoNotOptimize(estimated_vertex_normals(mesh));
}
BENCHMARK(BM_EstimatedNormals)->Unit(benchmark::kMillisecond);

}  // namespace
