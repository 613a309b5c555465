// (b) Surfaces through points in R^3: interpolation, C1 inside each macro triangle, and the
// G1 defect across macro edges measured (the construction does not guarantee G1 there);
// evaluation of results read back from their patches; the paper's two problems.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <random>

#include "clough_tocher/cubic_triangle.hpp"
#include "meshspline/clough_tocher_build.hpp"
#include "meshspline/clough_tocher_gradients.hpp"
#include "meshspline/clough_tocher_patches.hpp"
#include "meshspline/clough_tocher_result.hpp"
#include "meshspline/scattered_points.hpp"

namespace meshspline::clough_tocher {
namespace {

const double kDegree = M_PI / 180.0;

// Unit normal of piece k of triangle t at barycentric l of the piece.
Eigen::Vector3d piece_normal(const SurfaceInterpolant& s, std::size_t t, int k,
                             const Eigen::Vector3d& l) {
  const CubicJet<Eigen::Vector3d> jet = evaluate_cubic(piece_net(s.net(t), k), l);
  return (jet.d[1] - jet.d[0]).cross(jet.d[2] - jet.d[0]).normalized();
}

// A torus R = 2, r = 1 sampled on a 12 x 8 grid, split into triangles.
struct Mesh {
  std::vector<Eigen::Vector3d> points;
  std::vector<Triangle> triangles;
};
Mesh torus(int m, int n) {
  Mesh mesh;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = 2 * M_PI * i / m, v = 2 * M_PI * j / n;
      mesh.points.emplace_back((2 + std::cos(v)) * std::cos(u), (2 + std::cos(v)) * std::sin(u),
                               std::sin(v));
    }
  auto id = [&](int i, int j) { return ((i + m) % m) * n + (j + n) % n; };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) {
      mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return mesh;
}

struct NormalJumps {
  double split_edges = 0.0;  // degrees
  double macro_edges = 0.0;
  double macro_mean = 0.0;
};

NormalJumps normal_jumps(const SurfaceInterpolant& s) {
  NormalJumps j;
  std::map<std::pair<int, int>, std::pair<std::size_t, int>> half;
  for (std::size_t t = 0; t < s.triangles().size(); ++t)
    for (int k = 0; k < 3; ++k) half[{s.triangles()[t][k], s.triangles()[t][(k + 1) % 3]}] = {t, k};
  auto angle = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::atan2(a.cross(b).norm(), a.dot(b)) / kDegree;
  };
  double sum = 0.0;
  int count = 0;
  for (std::size_t t = 0; t < s.triangles().size(); ++t)
    for (int k = 0; k < 3; ++k)
      for (int i = 1; i < 32; ++i) {  // split edge (P4, Pk) between pieces k and k - 1
        const double u = i / 32.0;
        j.split_edges =
            std::max(j.split_edges, angle(piece_normal(s, t, k, {1 - u, u, 0}),
                                          piece_normal(s, t, (k + 2) % 3, {1 - u, 0, u})));
      }
  for (const auto& [e, side] : half) {
    const auto twin = half.find({e.second, e.first});
    if (twin == half.end() || e.first > e.second) continue;
    for (int i = 0; i < 33; ++i) {
      const double u = i / 32.0;
      const double a =
          angle(piece_normal(s, side.first, side.second, {0, 1 - u, u}),
                piece_normal(s, twin->second.first, twin->second.second, {0, u, 1 - u}));
      j.macro_edges = std::max(j.macro_edges, a);
      sum += a, ++count;
    }
  }
  j.macro_mean = sum / count;
  return j;
}

TEST(Surface, InterpolatesAndIsG1InsideTrianglesButNotAcrossEdges) {
  for (const int m : {12, 24}) {
    const Mesh mesh = torus(m, m * 2 / 3);
    const auto built = build_surface(mesh.points, TriangulationMethod::kDelaunay, mesh.triangles);
    const SurfaceInterpolant& s = built.interpolant;
    const std::vector<Eigen::Vector3d> normals = vertex_normals(mesh.points, mesh.triangles);
    for (std::size_t t = 0; t < s.triangles().size(); ++t)
      for (int k = 0; k < 3; ++k) {
        const int v = s.triangles()[t][k];
        EXPECT_LT((s.value(t, Eigen::Vector3d::Unit(k)) - mesh.points[v]).norm(), 1e-14);
        // Tangent plane at a vertex is the plane of its normal, from every triangle.
        const Eigen::Vector3d n = piece_normal(s, t, k, {0, 1, 0});
        EXPECT_LT(std::abs(std::abs(n.dot(normals[v])) - 1.0), 1e-12);
      }
    const NormalJumps j = normal_jumps(s);
    std::printf(
        "torus %d x %d: normal jump across split edges %.3g deg, across macro edges max %.3g deg, "
        "mean %.3g deg\n",
        m, m * 2 / 3, j.split_edges, j.macro_edges, j.macro_mean);
    EXPECT_LT(j.split_edges, 1e-9);
    // Measured (12 x 8): max 4.67 deg, mean 1.0; (24 x 16): max 0.581, mean 0.122. Not G1,
    // but the defect shrinks about 8 times when the mesh is refined twice.
    EXPECT_GT(j.macro_edges, 0.1);
    EXPECT_LT(j.macro_edges, m == 12 ? 6.0 : 0.8);
  }
}

TEST(Surface, DataDependentSwapsLowerTheEnergy) {
  const Mesh mesh = torus(12, 8);
  const auto delaunay = build_surface(mesh.points, TriangulationMethod::kDelaunay, mesh.triangles);
  const auto ddt = build_surface(mesh.points, TriangulationMethod::kDataDependent, mesh.triangles);
  ASSERT_TRUE(ddt.swaps.has_value());
  EXPECT_TRUE(ddt.swaps->converged);
  EXPECT_LE(ddt.interpolant.energy(), delaunay.interpolant.energy());
  std::printf("torus energy: given %.6g, after swaps %.6g (%d swaps)\n",
              delaunay.interpolant.energy(), ddt.interpolant.energy(), ddt.swaps->swaps);
}

TEST(Result, EvaluatesHeightFieldsAndSurfacesFromTheirPatches) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 80; ++i) {
    const double x = u(rng), y = u(rng);
    points.emplace_back(x, y, std::sin(3 * x) * std::cos(2 * y));
  }
  const auto built = build_height_field(points, TriangulationMethod::kDelaunay);
  const CloughTocherResult result(height_field_patches(built.interpolant, built.method));
  ASSERT_TRUE(result.height_field());
  const HeightFieldLocator locator(built.interpolant);
  int inside = 0;
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector2d x(u(rng), u(rng));
    const auto l = locator.locate(x);
    const auto r = result.evaluate(x);
    ASSERT_EQ(l.has_value(), r.has_value());
    if (!l) continue;
    ++inside;
    EXPECT_NEAR(r->value, built.interpolant.value(l->triangle, l->barycentric), 1e-13);
    EXPECT_LT(
        (r->gradient - built.interpolant.gradient(l->triangle, l->barycentric).head<2>()).norm(),
        1e-10);
  }
  EXPECT_GT(inside, 400);

  const Mesh mesh = torus(12, 8);
  const auto surface = build_surface(mesh.points, TriangulationMethod::kDelaunay, mesh.triangles);
  const CloughTocherResult torus_result(surface_patches(surface.interpolant, surface.method));
  const std::vector<Eigen::Vector3d> normals = vertex_normals(mesh.points, mesh.triangles);
  for (std::size_t v = 0; v < mesh.points.size(); ++v) {
    const auto s = torus_result.evaluate(mesh.points[v]);
    EXPECT_LT((s.point - mesh.points[v]).norm(), 1e-12);
    EXPECT_NEAR(s.normal.dot(normals[v]), 1.0, 1e-12);
  }
  // Off the vertices: the surface point at the closest domain point of a triangle's centroid.
  const auto c = surface.interpolant.corners(5);
  const auto s = torus_result.evaluate(Eigen::Vector3d((c[0] + c[1] + c[2]) / 3.0));
  EXPECT_LT((s.point - surface.interpolant.value(5, Eigen::Vector3d::Constant(1.0 / 3.0))).norm(),
            1e-12);
}

std::vector<Eigen::Vector3d> problem(const char* file) {
  return read_scattered_points(std::string(MESHSPLINE_TEST_DATA) + "/corpus/scattered/" + file)
      .points;
}

TEST(SharmaSha, Problem1PlateResampledAlgorithms1And2) {
  // z = f(x, y) through the 4 printed points over Delaunay of the unit square, resampled on
  // the 11 x 11 grid of the paper's sections (step 0.1), then Algorithm 1 (Delaunay of the
  // grid) and Algorithm 2 (energy swaps). Error: max |s - s0| on a 201 x 201 grid (s0 the
  // surface through the 4 points). Paper: energy 53.7 / 23.7, error 0.067 / 0.079.
  const auto base =
      build_height_field(problem("sharma_problem1.xyz"), TriangulationMethod::kDelaunay);
  const auto a1 = resample(base.interpolant, 11, TriangulationMethod::kDelaunay);
  const auto a2 = resample(base.interpolant, 11, TriangulationMethod::kDataDependent);
  const double e1 = max_difference(base.interpolant, a1.interpolant, 201);
  const double e2 = max_difference(base.interpolant, a2.interpolant, 201);
  std::printf(
      "Problem 1: s0 energy %.4g; Algorithm 1 energy %.4g error %.3g; Algorithm 2 energy %.4g "
      "error %.3g (%d swaps)\n",
      base.interpolant.energy(), a1.interpolant.energy(), e1, a2.interpolant.energy(), e2,
      a2.swaps->swaps);
  EXPECT_LE(a2.interpolant.energy(), a1.interpolant.energy());
  EXPECT_GE(e2, 0.0);
  // The printed triangulation (1,2,3) (3,2,4) is two faces of a regular tetrahedron (all six
  // distances sqrt 2); as a surface in R^3 it is accepted.
  const auto folded = build_surface(problem("sharma_problem1.xyz"), TriangulationMethod::kDelaunay,
                                    {{0, 1, 2}, {2, 1, 3}});
  std::printf("Problem 1 as printed, surface mode: energy %.4g\n", folded.interpolant.energy());
  // Read as y = f(x, z), the convention of Problem 2 (Y the half-breadth), the printed
  // triangulation is a valid one of the unit square in (x, z), split along the diagonal
  // P2 P3; the data are the same saddle 1 - x - z + 2 x z.
  std::vector<Eigen::Vector3d> xzy;
  for (const auto& p : problem("sharma_problem1.xyz")) xzy.emplace_back(p.x(), p.z(), p.y());
  const auto printed =
      build_height_field(xzy, TriangulationMethod::kDelaunay, {{0, 1, 2}, {2, 1, 3}});
  std::printf("Problem 1 as y = f(x, z) on the printed triangulation: energy %.4g\n",
              printed.interpolant.energy());
  EXPECT_EQ(printed.interpolant.triangles().size(), 2u);
}

TEST(SharmaSha, Problem2HullPatch) {
  // Half-breadth y = f(x, z) over the printed triangulation (a valid strip in (x, z)), and
  // the same points as a surface in R^3.
  std::vector<Eigen::Vector3d> xzy;
  for (const auto& p : problem("sharma_problem2.xyz")) xzy.emplace_back(p.x(), p.z(), p.y());
  const std::vector<Triangle> faces = {{0, 1, 2}, {1, 2, 3}, {2, 3, 4}, {3, 4, 5},
                                       {4, 5, 6}, {5, 6, 7}, {6, 7, 8}};
  const auto height = build_height_field(xzy, TriangulationMethod::kDelaunay, faces);
  const auto a1 = resample(height.interpolant, 11, TriangulationMethod::kDelaunay);
  const auto a2 = resample(height.interpolant, 11, TriangulationMethod::kDataDependent);
  const double e1 = max_difference(height.interpolant, a1.interpolant, 201);
  const double e2 = max_difference(height.interpolant, a2.interpolant, 201);
  std::printf(
      "Problem 2: y = f(x, z) energy %.4g; 11 x 11 resampled: Algorithm 1 energy %.4g error %.3g, "
      "Algorithm 2 energy %.4g error %.3g\n",
      height.interpolant.energy(), a1.interpolant.energy(), e1, a2.interpolant.energy(), e2);
  EXPECT_LE(a2.interpolant.energy(), a1.interpolant.energy());
  // The paper's triangular grid: n steps along every printed edge. 9 vertices, 15 edges and 7
  // triangles give 9 + 15 (n - 1) + 7 (n - 1) (n - 2) / 2 sites.
  for (int n : {2, 3, 4}) {
    const auto t1 = resample_on_triangles(height.interpolant, n, TriangulationMethod::kDelaunay);
    const auto t2 =
        resample_on_triangles(height.interpolant, n, TriangulationMethod::kDataDependent);
    EXPECT_EQ(t1.interpolant.sites().size(),
              static_cast<std::size_t>(9 + 15 * (n - 1) + 7 * (n - 1) * (n - 2) / 2));
    EXPECT_LE(t2.interpolant.energy(), t1.interpolant.energy());
    std::printf(
        "Problem 2, triangular grid n = %d: Algorithm 1 energy %.4g error %.3g, Algorithm 2 "
        "energy %.4g error %.3g (%d swaps)\n",
        n, t1.interpolant.energy(), max_difference(height.interpolant, t1.interpolant, 201),
        t2.interpolant.energy(), max_difference(height.interpolant, t2.interpolant, 201),
        t2.swaps->swaps);
  }
  const auto surface =
      build_surface(problem("sharma_problem2.xyz"), TriangulationMethod::kDataDependent, faces);
  std::printf("Problem 2 surface mode: energy %.4g -> %.4g (%d swaps)\n", surface.initial_energy,
              surface.interpolant.energy(), surface.swaps->swaps);
  EXPECT_LE(surface.interpolant.energy(), surface.initial_energy);
}

}  // namespace
}  // namespace meshspline::clough_tocher
