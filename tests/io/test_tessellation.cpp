#include "io/tessellation.hpp"

#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <utility>

#include "io/patch_fixtures.hpp"
#include "meshspline/error.hpp"

namespace meshspline::io {
namespace {

// Number of undirected edges used by exactly one triangle.
int boundary_edge_count(const Tessellation& mesh) {
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++uses[std::minmax(t[k], t[(k + 1) % 3])];
  int boundary = 0;
  for (const auto& [edge, n] : uses) boundary += n == 1;
  return boundary;
}

// Each directed edge once: consistent orientation.
bool consistently_oriented(const Tessellation& mesh) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      if (++directed[{t[k], t[(k + 1) % 3]}] > 1) return false;
  return true;
}

TEST(Tessellation, ClosedCubeIsWatertightForFixedAndAdaptiveSampling) {
  for (const PatchSet& cube : {testing::pillowed_cube(3, 0.4), testing::pillowed_cube(5, 0.25)}) {
    for (const TessellationOptions& options :
         {TessellationOptions{2, 0}, TessellationOptions{7, 0}, TessellationOptions{0, 1e-3}}) {
      const Tessellation mesh = tessellate(cube, options);
      EXPECT_EQ(boundary_edge_count(mesh), 0);
      EXPECT_TRUE(consistently_oriented(mesh));
      // Euler characteristic of a sphere: V - E + F = 2 with E = 3F / 2.
      EXPECT_EQ(
          static_cast<long>(mesh.positions.size()) - static_cast<long>(mesh.triangles.size()) / 2,
          2);
    }
  }
}

TEST(Tessellation, FixedSamplesGiveTheGridSizes) {
  const Tessellation mesh = tessellate(testing::sphere_like_patch(), {5, 0});
  EXPECT_EQ(mesh.positions.size(), 25u);
  EXPECT_EQ(mesh.triangles.size(), 32u);
  EXPECT_EQ(boundary_edge_count(mesh), 16);
  // 6 faces of 7 x 7 samples; 8 corners shared by 3 faces, 12 edges x 5 inner samples by 2.
  EXPECT_EQ(tessellate(testing::pillowed_cube(3, 0.4), {7, 0}).positions.size(),
            6u * 49 - 8 * 2 - 12 * 5);
}

TEST(Tessellation, NormalsPointOutwardOnTheCube) {
  const Tessellation mesh = tessellate(testing::pillowed_cube(3, 0.4), {6, 0});
  for (std::size_t k = 0; k < mesh.positions.size(); ++k) {
    EXPECT_NEAR(mesh.normals[k].norm(), 1.0, 1e-12);
    EXPECT_GT(mesh.normals[k].dot(mesh.positions[k]), 0.0) << k;
  }
}

// Adaptive rule: the mesh stays within the chord tolerance of the surface, measured at
// triangle centroids and edge midpoints against the surface at the same parameters.
TEST(Tessellation, AdaptiveSamplingMeetsTheChordTolerance) {
  const PatchSet sphere = testing::sphere_like_patch();
  const BSplineSurface& s = sphere.patches[0].surface;
  for (double tolerance : {1e-2, 1e-3, 1e-4}) {
    const std::array<int, 2> counts = segment_counts(sphere, {0, tolerance})[0];
    const int nu = counts[0], nv = counts[1];
    double worst = 0;
    const auto param = [&](double i, double j) {
      return std::pair{s.u_start() + (s.u_end() - s.u_start()) * i / nu,
                       s.v_start() + (s.v_end() - s.v_start()) * j / nv};
    };
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j)
        // Points of the two triangles (i,j)-(i+1,j)-(i+1,j+1) and (i,j)-(i+1,j+1)-(i,j+1).
        for (const auto& [a, b] : std::vector<std::pair<double, double>>{{0.5, 0},
                                                                         {1, 0.5},
                                                                         {0.5, 0.5},
                                                                         {0, 0.5},
                                                                         {0.5, 1},
                                                                         {2.0 / 3, 1.0 / 3},
                                                                         {1.0 / 3, 2.0 / 3}}) {
          // Linear interpolation of the corner samples at barycentric (a, b) of the cell.
          const auto [u0, v0] = param(i, j);
          const auto [u1, v1] = param(i + 1, j + 1);
          const Eigen::Vector3d p00 = s.evaluate(u0, v0), p11 = s.evaluate(u1, v1);
          const Eigen::Vector3d p10 = s.evaluate(u1, v0), p01 = s.evaluate(u0, v1);
          const Eigen::Vector3d linear =
              a >= b ? Eigen::Vector3d(p00 + a * (p10 - p00) + b * (p11 - p10))
                     : Eigen::Vector3d(p00 + b * (p01 - p00) + a * (p11 - p01));
          const auto [u, v] = param(i + a, j + b);
          worst = std::max(worst, (linear - s.evaluate(u, v)).norm());
        }
    EXPECT_LE(worst, tolerance) << "segments " << nu << " x " << nv;
    EXPECT_GT(worst, tolerance / 100) << "the rule should not oversample wildly";
  }
}

// z = a x^2 + b y^2 over [-1, 1]^2 as a biquadratic Bezier patch (x^2 has Bernstein
// coefficients 1, -1, 1): curvatures against the Monge-patch closed forms.
TEST(Tessellation, CurvaturesMatchTheClosedFormOfAGraph) {
  const double a = 0.7, b = -0.3;
  const double c[3] = {1, -1, 1};
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) points.emplace_back(i - 1.0, j - 1.0, a * c[i] + b * c[j]);
  PatchSet set;
  Patch patch;
  patch.surface = BSplineSurface(2, 2, testing::bezier_knots(2, -1, 1),
                                 testing::bezier_knots(2, -1, 1), 3, 3, points);
  set.patches.push_back(patch);
  const Tessellation mesh = tessellate(set, {9, 0});
  ASSERT_EQ(mesh.positions.size(), 81u);
  for (std::size_t k = 0; k < mesh.positions.size(); ++k) {
    const double x = mesh.positions[k].x(), y = mesh.positions[k].y();
    EXPECT_NEAR(mesh.positions[k].z(), a * x * x + b * y * y, 1e-14);
    const double fx = 2 * a * x, fy = 2 * b * y, fxx = 2 * a, fyy = 2 * b;
    const double w = 1 + fx * fx + fy * fy;
    const double gauss = fxx * fyy / (w * w);
    const double mean = ((1 + fx * fx) * fyy + (1 + fy * fy) * fxx) / (2 * std::pow(w, 1.5));
    const VertexCurvature& got = mesh.curvatures[k];
    EXPECT_NEAR(got.gauss, gauss, 1e-12);
    EXPECT_NEAR(got.mean, mean, 1e-12);
    EXPECT_NEAR(got.k1, mean + std::sqrt(mean * mean - gauss), 1e-12);
    EXPECT_NEAR(got.k2, mean - std::sqrt(mean * mean - gauss), 1e-12);
    EXPECT_LE((mesh.normals[k] - Eigen::Vector3d(-fx, -fy, 1).normalized()).norm(), 1e-14);
  }
}

// More patches than one block of the parallel sampling (1024), copies of the cube's patches:
// the same mesh bit for bit on one and two threads, its vertices the B-splines' own points.
TEST(Tessellation, TheSameOnAnyThreadCountAndThePatchesPoints) {
  const PatchSet cube = testing::pillowed_cube(5, 0.25);
  PatchSet many;
  many.method = cube.method;
  for (int copy = 0; copy < 200; ++copy) {
    for (Patch patch : cube.patches) {
      std::vector<Eigen::Vector3d> points = patch.surface.control_points();
      for (Eigen::Vector3d& c : points) c.x() += 3.0 * copy;
      const BSplineSurface& s = patch.surface;
      patch.surface = BSplineSurface(s.degree_u(), s.degree_v(), s.knots_u(), s.knots_v(),
                                     s.count_u(), s.count_v(), std::move(points));
      many.patches.push_back(std::move(patch));
    }
  }
  const auto run = [&](int threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    return tessellate(many, {5, 0});
  };
  const Tessellation one = run(1), two = run(2);
  ASSERT_EQ(one.positions.size(), two.positions.size());
  EXPECT_EQ(0, std::memcmp(one.positions.data(), two.positions.data(),
                           one.positions.size() * sizeof(Eigen::Vector3d)));
  EXPECT_EQ(0, std::memcmp(one.normals.data(), two.normals.data(),
                           one.normals.size() * sizeof(Eigen::Vector3d)));
  EXPECT_EQ(one.triangles, two.triangles);
  EXPECT_EQ(one.positions.size(), 200u * (6 * 25 - 8 * 2 - 12 * 3));
  // The last copy's first patch: its first vertex is its corner, its middle S(1/2, 1/2).
  const BSplineSurface& last = many.patches[many.patches.size() - 6].surface;
  const std::size_t first = one.positions.size() - (6 * 25 - 8 * 2 - 12 * 3);
  EXPECT_LT((one.positions[first] - last.evaluate(last.u_start(), last.v_start())).norm(), 1e-14);
  const double um = 0.5 * (last.u_start() + last.u_end()),
               vm = 0.5 * (last.v_start() + last.v_end());
  EXPECT_LT((one.positions[first + 12] - last.evaluate(um, vm)).norm(), 1e-14);
}

TEST(Tessellation, InvalidOptionsAreErrors) {
  const PatchSet set = testing::sphere_like_patch();
  EXPECT_THROW(tessellate(set, {0, 0}), InputError);
  EXPECT_THROW(tessellate(set, {1, 0}), InputError);
  EXPECT_THROW(tessellate(set, {0, -1}), InputError);
  EXPECT_THROW(tessellate(set, {0, std::nan("")}), InputError);
}

}  // namespace
}  // namespace meshspline::io
