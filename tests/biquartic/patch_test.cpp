// The shape functions and the patch solve of seed 001 Sec. 3.2 against independent
// computations (end conditions, quadrature, de Casteljau of the Bernstein form, bilinear
// reproduction).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>

#include "biquartic/bicubic_curve.hpp"
#include "biquartic/biquartic_patch.hpp"
#include "biquartic/shape_functions.hpp"

namespace meshspline::biquartic {
namespace {

TEST(ShapeFunctions, EndConditionsOfFigure5) {
  // value and slope at 0 and 1 of H0, H1, T0, T1, B
  const double expected[5][4] = {
      {1, 0, 0, 0}, {0, 0, 1, 0}, {0, 1, 0, 0}, {0, 0, 0, 1}, {0, 0, 0, 0}};
  for (int i = 0; i < 5; ++i) {
    EXPECT_DOUBLE_EQ(shape_values(0)(i), expected[i][0]);
    EXPECT_DOUBLE_EQ(shape_values(0, 1)(i), expected[i][1]);
    EXPECT_DOUBLE_EQ(shape_values(1)(i), expected[i][2]);
    EXPECT_DOUBLE_EQ(shape_values(1, 1)(i), expected[i][3]);
  }
  EXPECT_DOUBLE_EQ(shape_values(0.5)(kBubble), 1.0 / 16);
}

TEST(ShapeFunctions, GramMatricesMatchQuadratureAndBernsteinFormMatchesValues) {
  // 5-point Gauss-Legendre, exact for the degree-8 products
  const double x[5] = {0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                       0.9061798459386640};
  const double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                       0.2369268850561891, 0.2369268850561891};
  for (int order = 0; order <= 2; ++order) {
    Eigen::Matrix<double, 5, 5> q = Eigen::Matrix<double, 5, 5>::Zero();
    for (int k = 0; k < 5; ++k) {
      const Eigen::Matrix<double, 5, 1> f = shape_values(0.5 + 0.5 * x[k], order);
      q += 0.5 * w[k] * f * f.transpose();
    }
    EXPECT_LT((q - shape_gram(order)).cwiseAbs().maxCoeff(), 1e-14) << order;
  }
  const Eigen::Matrix<double, 5, 5> b = shape_bernstein();
  for (double t : {0.0, 0.3, 0.77, 1.0}) {
    Eigen::Matrix<double, 5, 1> bernstein;
    for (int j = 0; j < 5; ++j)
      bernstein(j) = std::tgamma(5) / (std::tgamma(j + 1) * std::tgamma(5 - j)) * std::pow(t, j) *
                     std::pow(1 - t, 4 - j);
    EXPECT_LT((b * bernstein - shape_values(t)).cwiseAbs().maxCoeff(), 1e-15) << t;
  }
}

// A parallelogram with one constant normal: straight edges, constant normal fields; the
// least-energy patch is the bilinear (here affine) map, whose thin-plate energy is zero.
TEST(HermitePatch, ReproducesAFlatParallelogram) {
  const Eigen::Vector3d p00(0, 0, 0), a(2, 0.5, 0), b(0.3, 1.5, 0);
  const Eigen::Vector3d n(0, 0, 1);
  const CubicNormal normal{n, n, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  auto side = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
    return BoundaryCurve{edge_curve(p, n, q, n), normal};
  };
  const PatchBoundaryCurves sides{side(p00, p00 + a), side(p00 + a, p00 + a + b),
                                  side(p00 + b, p00 + a + b), side(p00, p00 + b)};
  for (PatchKind kind : {PatchKind::kBiquartic, PatchKind::kBicubic}) {
    const BiquarticPatch patch = hermite_patch(sides, kind);
    for (double u : {0.0, 0.25, 0.6, 1.0})
      for (double v : {0.0, 0.4, 0.9})
        EXPECT_LT((patch.surface.evaluate(u, v) - (p00 + u * a + v * b)).norm(), 1e-14);
  }
}

// Fig. 6: the spherical patch on the cube face x = 1, normals p - (1/2, 1/2, 1/2). The
// corners, the edge curves and the normals along them are met; N . S_v = 0 along the
// south side at points other than the 6 collocation points.
TEST(HermitePatch, SphericalPatchOfFigure6MeetsItsBoundaryData) {
  const Eigen::Vector3d c(0.5, 0.5, 0.5);
  const Eigen::Vector3d p[4] = {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}};
  auto side = [&](int i, int j) {
    const Eigen::Vector3d ni = (p[i] - c).normalized(), nj = (p[j] - c).normalized();
    const HermiteCurve curve = edge_curve(p[i], ni, p[j], nj);
    return BoundaryCurve{curve, minimal_cubic_normal(curve, ni, nj).normal};
  };
  // By symmetry the minimal normals already agree at each corner (no slope correction).
  const PatchBoundaryCurves sides{side(0, 1), side(1, 2), side(3, 2), side(0, 3)};
  const BiquarticPatch patch = hermite_patch(sides, PatchKind::kBiquartic);
  EXPECT_LT(patch.g1_residual, 1e-14);
  for (double t = 0; t <= 1; t += 0.05) {
    const SurfacePartials d = patch.surface.derivatives(t, 0, 1, 1);
    EXPECT_LT((d.partials[0][0] - sides.south.curve.position(t)).norm(), 1e-14);
    const Eigen::Vector3d normal = d.partials[1][0].cross(d.partials[0][1]).normalized();
    EXPECT_LT(normal.cross(sides.south.normal.value(t).normalized()).norm(), 1e-13) << t;
  }
}

// The patch minimizes the thin-plate energy of its change from the bilinearly blended Coons
// patch of its sides, so where a surface through the sides meets the G1 conditions and is
// that Coons patch, the patch is that surface. The expected surfaces here are evaluated from
// their definitions, not from coefficients.
void expect_patch_is(const PatchBoundaryCurves& sides,
                     const std::function<Eigen::Vector3d(double, double)>& surface) {
  for (PatchKind kind : {PatchKind::kBiquartic, PatchKind::kBicubic}) {
    const BiquarticPatch patch = hermite_patch(sides, kind);
    EXPECT_LT(patch.g1_residual, 1e-14);
    double worst = 0;
    for (int i = 0; i <= 10; ++i)
      for (int j = 0; j <= 10; ++j)
        worst = std::max(
            worst,
            (patch.surface.evaluate(i / 10.0, j / 10.0) - surface(i / 10.0, j / 10.0)).norm());
    EXPECT_LT(worst, 1e-14) << (kind == PatchKind::kBiquartic ? "biquartic" : "bicubic");
  }
}

CubicNormal linear_normal(const Eigen::Vector3d& n0, const Eigen::Vector3d& n1) {
  return {n0, n1, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
}

// A translational surface X(u, v) = C(u) + v d, a cylinder piece: C the arc edge curve of a
// quarter circle with radial normals, d along the axis. Its normal along C is C' x d, in the
// circle's plane, which the minimal cubic normal of C is by symmetry; along the straight
// sides it is constant. Its Coons patch is itself (zero correction).
TEST(HermitePatch, TranslationalSurfaceIsItsCoonsPatch) {
  const Eigen::Vector3d centre(0.5, 0.5, 0), d(0, 0, 1.3);
  const Eigen::Vector3d p0(1, 0, 0), p1(1, 1, 0);
  const Eigen::Vector3d n0 = (p0 - centre).normalized(), n1 = (p1 - centre).normalized();
  const HermiteCurve c = edge_curve(p0, n0, p1, n1);
  const CubicNormal along = minimal_cubic_normal(c, n0, n1).normal;
  const PatchBoundaryCurves sides{{c, along},
                                  {edge_curve(p1, n1, p1 + d, n1), linear_normal(n1, n1)},
                                  {edge_curve(p0 + d, n0, p1 + d, n1), along},
                                  {edge_curve(p0, n0, p0 + d, n0), linear_normal(n0, n0)}};
  expect_patch_is(sides,
                  [&](double u, double v) { return Eigen::Vector3d(c.position(u) + v * d); });
}

// A hyperbolic paraboloid X(u, v) = (u, v, uv) (straight sides, twist (0, 0, 1)), and a planar
// quad that is not a parallelogram: each is the bilinear interpolant of its corners, the Coons
// patch of its straight sides. Along each side of the paraboloid the normal X_u x X_v =
// (-v, -u, 1) is linear (a cubic normal with a2 = a3 = 0).
TEST(HermitePatch, BilinearSurfacesAreTheirCoonsPatches) {
  auto saddle = [](double u, double v) { return Eigen::Vector3d(u, v, u * v); };
  auto normal = [](double u, double v) { return Eigen::Vector3d(-v, -u, 1); };
  auto side = [&](double u0, double v0, double u1, double v1) {
    const Eigen::Vector3d m0 = normal(u0, v0), m1 = normal(u1, v1);
    return BoundaryCurve{
        edge_curve(saddle(u0, v0), m0.normalized(), saddle(u1, v1), m1.normalized()),
        linear_normal(m0, m1)};
  };
  expect_patch_is({side(0, 0, 1, 0), side(1, 0, 1, 1), side(0, 1, 1, 1), side(0, 0, 0, 1)}, saddle);

  const Eigen::Vector3d p[4] = {{0, 0, 0}, {2, 0.1, 0}, {1.5, 1, 0}, {0.3, 1.2, 0}};
  const Eigen::Vector3d n(0, 0, 1);
  auto flat = [&](int i, int j) {
    return BoundaryCurve{edge_curve(p[i], n, p[j], n), linear_normal(n, n)};
  };
  expect_patch_is({flat(0, 1), flat(1, 2), flat(3, 2), flat(0, 3)}, [&](double u, double v) {
    return Eigen::Vector3d((1 - u) * (1 - v) * p[0] + u * (1 - v) * p[1] + u * v * p[2] +
                           (1 - u) * v * p[3]);
  });
}

TEST(BicubicCurve, LinearNormalOrthogonalAlongTheCurve) {
  const Eigen::Vector3d p0(0, 0, 0), p1(1, 0.2, 0.1);
  const Eigen::Vector3d n0 = Eigen::Vector3d(0.1, 0.2, 1).normalized();
  const Eigen::Vector3d n1 = Eigen::Vector3d(-0.3, 0.1, 1).normalized();
  const BicubicCurveFit fit = bicubic_edge_curve(p0, n0, p1, n1);
  EXPECT_LT(fit.residual, 1e-14);
  for (double x = 0; x <= 1; x += 0.05)
    EXPECT_LT(std::abs(((1 - x) * n0 + x * n1).dot(fit.curve.derivative(x, 1))), 1e-14) << x;
  // degenerate case of Sec. 4.2: parallel normals not orthogonal to the edge
  const Eigen::Vector3d n = Eigen::Vector3d(0.6, 0, 0.8);
  EXPECT_GT(bicubic_edge_curve(p0, n, Eigen::Vector3d(1, 0, 0), n).residual, 0.1);
  // parallel and orthogonal: the straight segment
  const BicubicCurveFit flat = bicubic_edge_curve(p0, {0, 0, 1}, {1, 0, 0}, {0, 0, 1});
  EXPECT_LT(flat.residual, 1e-15);
  EXPECT_LT((flat.curve.position(0.3) - Eigen::Vector3d(0.3, 0, 0)).norm(), 1e-15);
}

}  // namespace
}  // namespace meshspline::biquartic
