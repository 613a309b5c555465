// Theorem 1 checked against what it must do: reproduce quadratics (also on triangles in R^3
// whose xy projection has zero area), interpolate values and gradients, and be C1 across the
// split edges and the macro edges, each measured at 33 points per edge.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "clough_tocher/cubic_triangle.hpp"
#include "meshspline/clough_tocher.hpp"
#include "meshspline/clough_tocher_interpolant.hpp"

namespace meshspline::clough_tocher {
namespace {

constexpr int kEdgeSamples = 33;

struct Quadratic {  // f(x) = c + b.x + x^T A x / 2 on R^3
  double c;
  Eigen::Vector3d b;
  Eigen::Matrix3d a;
  double operator()(const Eigen::Vector3d& x) const { return c + b.dot(x) + 0.5 * x.dot(a * x); }
  Eigen::Vector3d gradient(const Eigen::Vector3d& x) const { return b + a * x; }
};

Quadratic random_quadratic(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Quadratic q{n(rng), {n(rng), n(rng), n(rng)}, Eigen::Matrix3d::Zero()};
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) q.a(i, j) = q.a(j, i) = n(rng);
  return q;
}

// Random triangle with all angles above 15 degrees (rounding grows with 1 / sin(angle)).
std::array<Eigen::Vector3d, 3> random_triangle(std::mt19937& rng, bool planar) {
  std::normal_distribution<double> n(0.0, 1.0);
  for (;;) {
    std::array<Eigen::Vector3d, 3> p;
    for (auto& x : p) x = Eigen::Vector3d(n(rng), n(rng), planar ? 0.0 : n(rng));
    double smallest = 1.0;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = (p[(k + 1) % 3] - p[k]).normalized(),
                            b = (p[(k + 2) % 3] - p[k]).normalized();
      smallest = std::min(smallest, a.cross(b).norm());
    }
    if (smallest > std::sin(15.0 * M_PI / 180.0)) return p;
  }
}

Eigen::Vector3d random_barycentric(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::Vector3d l(u(rng), u(rng), u(rng));
  return l / l.sum();
}

// Gradient of f restricted to the triangle's plane.
Eigen::Vector3d in_plane(const std::array<Eigen::Vector3d, 3>& p, const Eigen::Vector3d& g) {
  const Eigen::Vector3d n = (p[1] - p[0]).cross(p[2] - p[0]).normalized();
  return g - n * n.dot(g);
}

ScalarInterpolant interpolant_of(const std::array<Eigen::Vector3d, 3>& p,
                                 const std::function<double(const Eigen::Vector3d&)>& f,
                                 const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& g) {
  return ScalarInterpolant({p[0], p[1], p[2]}, {f(p[0]), f(p[1]), f(p[2])},
                           {g(p[0]), g(p[1]), g(p[2])}, {{0, 1, 2}});
}

TEST(CloughTocherSplit, ReproducesQuadraticsInThePlaneAndInSpace) {
  std::mt19937 rng(7);
  double worst_value = 0.0, worst_gradient = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const bool planar = trial % 2 == 0;
    std::array<Eigen::Vector3d, 3> p = random_triangle(rng, planar);
    if (trial % 10 == 1) {  // vertical triangle: its projection on z = 0 is a segment
      p[1] = p[0] + Eigen::Vector3d(0.3, 0.9, 0.2);
      p[2] = p[0] + Eigen::Vector3d(0.6, 1.8, 1.0);
    }
    const Quadratic q = random_quadratic(rng);
    const ScalarInterpolant s =
        interpolant_of(p, q, [&](const Eigen::Vector3d& x) { return q.gradient(x); });
    for (int k = 0; k < 20; ++k) {
      const Eigen::Vector3d l = random_barycentric(rng);
      const Eigen::Vector3d x = l[0] * p[0] + l[1] * p[1] + l[2] * p[2];
      worst_value = std::max(worst_value, std::abs(s.value(0, l) - q(x)));
      worst_gradient =
          std::max(worst_gradient, (s.gradient(0, l) - in_plane(p, q.gradient(x))).norm());
    }
  }
  EXPECT_LT(worst_value, 1e-12);
  EXPECT_LT(worst_gradient, 1e-11);
}

TEST(CloughTocherSplit, DoesNotReproduceCubics) {
  // The linear cross-boundary derivative condition costs cubic precision: f = x^3 on the
  // unit triangle with exact gradients is off by a clearly non-rounding amount.
  const std::array<Eigen::Vector3d, 3> p = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0),
                                            Eigen::Vector3d(0, 1, 0)};
  const ScalarInterpolant s = interpolant_of(
      p, [](const Eigen::Vector3d& x) { return x.x() * x.x() * x.x(); },
      [](const Eigen::Vector3d& x) { return Eigen::Vector3d(3 * x.x() * x.x(), 0, 0); });
  double worst = 0.0;
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; i + j <= 20; ++j) {
      const Eigen::Vector3d l(1.0 - (i + j) / 20.0, i / 20.0, j / 20.0);
      worst = std::max(worst, std::abs(s.value(0, l) - std::pow(l[1], 3)));
    }
  EXPECT_GT(worst, 1e-3);
  EXPECT_LT(worst, 0.1);
}

TEST(CloughTocherSplit, ReproducesCubicsAlongTheMacroEdges) {
  // On a macro edge the interpolant is the cubic Hermite curve of the end values and edge
  // derivatives, whatever the rest of the scheme: a cubic's exact data give the cubic itself
  // there (value and derivative along the edge), so the error along an edge, e.g. a long hull
  // edge, is that curve's and no choice of the cross-boundary rule changes it.
  std::mt19937 rng(29);
  std::normal_distribution<double> n(0.0, 1.0);
  double worst_value = 0.0, worst_slope = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    const std::array<Eigen::Vector3d, 3> p = random_triangle(rng, true);
    std::array<double, 10> a;
    for (double& c : a) c = n(rng);
    const auto f = [&](const Eigen::Vector3d& x) {
      const double u = x.x(), v = x.y();
      return a[0] + a[1] * u + a[2] * v + a[3] * u * u + a[4] * u * v + a[5] * v * v +
             a[6] * u * u * u + a[7] * u * u * v + a[8] * u * v * v + a[9] * v * v * v;
    };
    const auto g = [&](const Eigen::Vector3d& x) {
      const double u = x.x(), v = x.y();
      return Eigen::Vector3d(
          a[1] + 2 * a[3] * u + a[4] * v + 3 * a[6] * u * u + 2 * a[7] * u * v + a[8] * v * v,
          a[2] + a[4] * u + 2 * a[5] * v + a[7] * u * u + 2 * a[8] * u * v + 3 * a[9] * v * v, 0.0);
    };
    const ScalarInterpolant s = interpolant_of(p, f, g);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e = p[(k + 1) % 3] - p[k];
      for (int i = 0; i < kEdgeSamples; ++i) {
        const double t = i / double(kEdgeSamples - 1);
        Eigen::Vector3d l = Eigen::Vector3d::Zero();
        l[k] = 1 - t, l[(k + 1) % 3] = t;
        const Eigen::Vector3d x = p[k] + t * e;
        worst_value =
            std::max(worst_value, std::abs(s.value(0, l) - f(x)) / (1.0 + std::abs(f(x))));
        const double slope = g(x).dot(e);
        worst_slope = std::max(worst_slope,
                               std::abs(s.gradient(0, l).dot(e) - slope) / (1.0 + std::abs(slope)));
      }
    }
  }
  EXPECT_LT(worst_value, 1e-12);
  EXPECT_LT(worst_slope, 1e-11);
}

TEST(CloughTocherSplit, InterpolatesValuesAndGradientsAtTheVertices) {
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const std::array<Eigen::Vector3d, 3> p = random_triangle(rng, trial % 2 == 0);
    const std::array<double, 3> v = {n(rng), n(rng), n(rng)};
    const std::array<Eigen::Vector3d, 3> g = {Eigen::Vector3d(n(rng), n(rng), n(rng)),
                                              Eigen::Vector3d(n(rng), n(rng), n(rng)),
                                              Eigen::Vector3d(n(rng), n(rng), n(rng))};
    const ScalarInterpolant s({p[0], p[1], p[2]}, {v[0], v[1], v[2]}, {g[0], g[1], g[2]},
                              {{0, 1, 2}});
    for (int i = 0; i < 3; ++i) {
      Eigen::Vector3d l = Eigen::Vector3d::Zero();
      l[i] = 1.0;
      EXPECT_NEAR(s.value(0, l), v[i], 1e-14);
      EXPECT_LT((s.gradient(0, l) - in_plane(p, g[i])).norm(), 1e-13 * (1.0 + g[i].norm()));
    }
  }
}

// Gradient of piece k's polynomial (extended beyond the piece) at barycentric l of the piece.
Eigen::Vector3d piece_gradient(const ScalarInterpolant& s, std::size_t t, int k,
                               const Eigen::Vector3d& l) {
  const std::array<Eigen::Vector3d, 3> sub = sub_triangle(s.corners(t), k);
  const CubicJet<double> jet = evaluate_cubic(piece_net(s.net(t), k), l);
  const std::array<Eigen::Vector3d, 3> g = barycentric_gradients(sub);
  return jet.d[0] * g[0] + jet.d[1] * g[1] + jet.d[2] * g[2];
}

TEST(CloughTocherSplit, IsC1AcrossTheSplitEdges) {
  std::mt19937 rng(13);
  std::normal_distribution<double> n(0.0, 1.0);
  double worst = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    const std::array<Eigen::Vector3d, 3> p = random_triangle(rng, trial % 2 == 0);
    const ScalarInterpolant s(
        {p[0], p[1], p[2]}, {n(rng), n(rng), n(rng)},
        {Eigen::Vector3d(n(rng), n(rng), n(rng)), Eigen::Vector3d(n(rng), n(rng), n(rng)),
         Eigen::Vector3d(n(rng), n(rng), n(rng))},
        {{0, 1, 2}});
    for (int k = 0; k < 3; ++k) {
      // Split edge (P4, P(k+1)) is edge (A, B) of piece k and edge (A, C) of piece k-1.
      const int before = (k + 2) % 3;
      for (int i = 0; i < kEdgeSamples; ++i) {
        const double t = i / double(kEdgeSamples - 1);
        const Eigen::Vector3d a = piece_gradient(s, 0, k, Eigen::Vector3d(1 - t, t, 0));
        const Eigen::Vector3d b = piece_gradient(s, 0, before, Eigen::Vector3d(1 - t, 0, t));
        worst = std::max(worst, (a - b).norm() / (1.0 + a.norm()));
      }
    }
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(CloughTocherSplit, IsC1AcrossAPlanarMacroEdge) {
  // Two triangles sharing edge (0, 1), arbitrary data: the full gradient matches.
  std::mt19937 rng(17);
  std::normal_distribution<double> n(0.0, 1.0);
  double worst = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d a(n(rng), n(rng), 0), b(n(rng), n(rng), 0);
    const Eigen::Vector3d mid = 0.5 * (a + b), normal = Eigen::Vector3d::UnitZ().cross(b - a);
    const Eigen::Vector3d c = mid + (0.3 + std::abs(n(rng))) * normal + n(rng) * (b - a);
    const Eigen::Vector3d d = mid - (0.3 + std::abs(n(rng))) * normal + n(rng) * (b - a);
    std::vector<Eigen::Vector3d> g;
    for (int i = 0; i < 4; ++i) g.emplace_back(n(rng), n(rng), 0);
    const ScalarInterpolant s({a, b, c, d}, {n(rng), n(rng), n(rng), n(rng)}, g,
                              {{0, 1, 2}, {1, 0, 3}});
    for (int i = 0; i < kEdgeSamples; ++i) {
      const double t = i / double(kEdgeSamples - 1);
      // Edge (a, b) is edge (P1, P2) = piece 0 of triangle 0 and edge (P2, P1) of triangle 1.
      const Eigen::Vector3d left = piece_gradient(s, 0, 0, Eigen::Vector3d(0, 1 - t, t));
      const Eigen::Vector3d right = piece_gradient(s, 1, 0, Eigen::Vector3d(0, t, 1 - t));
      worst = std::max(worst, (left - right).norm() / (1.0 + left.norm()));
    }
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(CloughTocherSplit, CrossEdgeDerivativeIsLinearOnTrianglesInSpace) {
  // What makes the 3D construction C1 across a macro edge: along each edge the in-plane
  // derivative perpendicular to the edge is the linear interpolant of the vertex data, so it
  // depends only on the edge's two vertices (and the direction), never on the third vertex.
  std::mt19937 rng(19);
  std::normal_distribution<double> n(0.0, 1.0);
  double worst = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    const std::array<Eigen::Vector3d, 3> p = random_triangle(rng, false);
    const std::array<Eigen::Vector3d, 3> g = {Eigen::Vector3d(n(rng), n(rng), n(rng)),
                                              Eigen::Vector3d(n(rng), n(rng), n(rng)),
                                              Eigen::Vector3d(n(rng), n(rng), n(rng))};
    const ScalarInterpolant s({p[0], p[1], p[2]}, {n(rng), n(rng), n(rng)}, {g[0], g[1], g[2]},
                              {{0, 1, 2}});
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e = p[(k + 1) % 3] - p[k];
      const Eigen::Vector3d normal = e.cross(p[(k + 2) % 3] - p[k]);
      const Eigen::Vector3d m = normal.cross(e).normalized();  // in-plane, across the edge
      for (int i = 0; i < kEdgeSamples; ++i) {
        const double t = i / double(kEdgeSamples - 1);
        const double cross = piece_gradient(s, 0, k, Eigen::Vector3d(0, 1 - t, t)).dot(m);
        const double linear = (1 - t) * g[k].dot(m) + t * g[(k + 1) % 3].dot(m);
        worst = std::max(worst, std::abs(cross - linear) / (1.0 + std::abs(linear)));
      }
    }
  }
  EXPECT_LT(worst, 1e-12);
}

}  // namespace
}  // namespace meshspline::clough_tocher
