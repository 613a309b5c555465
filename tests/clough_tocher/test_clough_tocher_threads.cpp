// The height-field build (gradients, coefficients, energy) on one thread and on two gives the
// same numbers, bit for bit.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "meshspline/clough_tocher_build.hpp"

namespace {

using namespace meshspline::clough_tocher;

// Franke-like: a sum of Gaussian bumps over [0, 1]^2.
std::vector<Eigen::Vector3d> franke_like_points(int n) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n; ++i) {
    const double x = unit(random), y = unit(random);
    points.emplace_back(x, y,
                        0.75 * std::exp(-(std::pow(9 * x - 2, 2) + std::pow(9 * y - 2, 2)) / 4) +
                            0.5 * std::exp(-(std::pow(9 * x - 7, 2) + std::pow(9 * y - 3, 2)) / 4));
  }
  return points;
}

BuildResult<double> build_on(int threads, const std::vector<Eigen::Vector3d>& points) {
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                  static_cast<std::size_t>(threads));
  return build_height_field(points, TriangulationMethod::kDelaunay);
}

std::uint64_t bits(double x) {
  return std::bit_cast<std::uint64_t>(x);
}

TEST(CloughTocherThreads, OneAndTwoThreadsGiveTheSameBits) {
  // 500 sites: the gradient loop below kParallelFrom (one thread), the ~1000-triangle loops
  // above it; 30000: all well above.
  for (int n : {500, 30000}) {
    const std::vector<Eigen::Vector3d> points = franke_like_points(n);
    const BuildResult<double> one = build_on(1, points), two = build_on(2, points);
    const ScalarInterpolant &a = one.interpolant, &b = two.interpolant;
    ASSERT_EQ(a.triangles(), b.triangles());
    ASSERT_GT(a.triangles().size(), static_cast<std::size_t>(n));
    for (std::size_t v = 0; v < a.gradients().size(); ++v)
      for (int k = 0; k < 3; ++k)
        ASSERT_EQ(bits(a.gradients()[v][k]), bits(b.gradients()[v][k])) << "site " << v;
    for (std::size_t t = 0; t < a.triangles().size(); ++t)
      for (int c = 0; c < 19; ++c)
        ASSERT_EQ(bits(a.net(t)[c]), bits(b.net(t)[c]))
            << "triangle " << t << ", coefficient " << c;
    EXPECT_EQ(bits(one.initial_energy), bits(two.initial_energy));
    EXPECT_EQ(bits(a.energy()), bits(b.energy()));
    // The energy is the sum of the triangles' energies in triangle order.
    double sum = 0.0;
    for (std::size_t t = 0; t < a.triangles().size(); ++t) sum += a.energy(t);
    EXPECT_EQ(bits(sum), bits(b.energy()));
    EXPECT_TRUE(std::isfinite(sum) && sum > 0.0);
  }
}

}  // namespace
