// g2_patch: the side curves equal Sec. 6.7's products evaluated pointwise from the Hermite
// splines of the end jets (hermite_spline.hpp, B-spline evaluation), and the patch equals the
// generic Coons patch (spline::coons_patch) of the same curves.
#include "coons/g2_patch.hpp"

#include <gtest/gtest.h>

#include <random>

#include "coons/hermite_spline.hpp"
#include "spline/coons_patch.hpp"

namespace meshspline::coons {
namespace {

using Eigen::Vector3d;

EdgeEnd random_end(std::mt19937& rng) {
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  EdgeEnd end;
  for (VectorEndJet* jet : {&end.spanning, &end.normal_cross, &end.second_normal_cross}) {
    for (Vector3d& v : *jet) v = {value(rng), value(rng), value(rng)};
  }
  for (ScalarEndJet* jet : {&end.p, &end.q, &end.r, &end.s, &end.a, &end.b, &end.c, &end.d}) {
    for (double& v : *jet) v = value(rng);
  }
  return end;
}

// The Hermite spline of order m through the edge-parameter jets: sign * (-1)^k jet[k] at the
// tail, sign * jet[k] at the head (edge_curves.hpp).
template <class Jet>
auto edge_spline(const Jet& tail, double tail_sign, const Jet& head, double head_sign, int m) {
  using Point =
      std::conditional_t<std::is_same_v<Jet, ScalarEndJet>, Eigen::Matrix<double, 1, 1>, Vector3d>;
  std::vector<Point> jet0, jet1;
  for (int k = 0; k <= m; ++k) {
    jet0.push_back(Point((k % 2 == 1 ? -tail_sign : tail_sign) * tail[k]));
    jet1.push_back(Point(head_sign * head[k]));
  }
  return hermite_spline(jet0, jet1);
}

TEST(G2Patch, SideCurvesAreTheProductsOfSec67) {
  std::mt19937 rng(5);
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const EdgeEnd tail = random_end(rng), head = random_end(rng);
    const G2Side side = g2_left_side(tail, head);
    const Curve3 i = edge_spline(tail.spanning, 1.0, head.spanning, 1.0, 4);
    const Curve3 t = edge_spline(tail.normal_cross, 1.0, head.normal_cross, -1.0, 3);
    const Curve3 e = edge_spline(tail.second_normal_cross, 1.0, head.second_normal_cross, 1.0, 2);
    const ScalarCurve rho = edge_spline(tail.r, -1.0, head.p, 1.0, 2);
    const ScalarCurve sigma = edge_spline(tail.s, 1.0, head.q, -1.0, 2);
    const ScalarCurve gamma = edge_spline(tail.c, -1.0, head.a, 1.0, 2);
    const ScalarCurve delta = edge_spline(tail.d, 1.0, head.b, -1.0, 2);
    const Curve3 boundary = to_curve(side.boundary);
    const Curve3 inward = to_curve(side.inward_derivative);
    const Curve3 second = to_curve(side.second_inward_derivative);
    for (int sample = 0; sample <= 30; ++sample) {
      const double u = sample / 30.0;
      const auto di = i.derivatives(u, 2);
      const auto dt = t.derivatives(u, 1);
      const double r = rho.evaluate(u)[0], s = sigma.evaluate(u)[0];
      const Vector3d z = r * di[1] + s * dt[0];
      const Vector3d w = r * r * di[2] + 2.0 * r * s * dt[1] + s * s * e.evaluate(u) +
                         gamma.evaluate(u)[0] * di[1] + delta.evaluate(u)[0] * dt[0];
      const double scale = 1.0 + z.norm() + w.norm();
      worst = std::max({worst, (boundary.evaluate(u) - di[0]).norm() / scale,
                        (inward.evaluate(u) - z).norm() / scale,
                        (second.evaluate(u) - w).norm() / scale});
    }
  }
  std::cout << "largest difference to the pointwise products, relative: " << worst << "\n";
  EXPECT_LE(worst, 1e-12);
}

TEST(G2Patch, EqualsTheGenericCoonsPatch) {
  std::mt19937 rng(9);
  std::array<G2Side, 4> sides;
  std::array<spline::CoonsCcwSide, 4> curves;
  for (int k = 0; k < 4; ++k) {
    sides[k] = g2_left_side(random_end(rng), random_end(rng));
    curves[k] = {to_curve(sides[k].boundary), to_curve(sides[k].inward_derivative),
                 to_curve(sides[k].second_inward_derivative)};
  }
  const G2Patch patch = g2_coons_patch(sides);
  const spline::CoonsBoundaryData data = spline::coons_data_from_ccw_sides(curves);
  const BSplineSurface reference = spline::coons_patch(data);
  ASSERT_EQ(reference.count_u(), kG2PatchCount);
  ASSERT_EQ(reference.count_v(), kG2PatchCount);
  EXPECT_EQ(reference.knots_u(), patch.surface.knots_u());
  EXPECT_EQ(reference.knots_v(), patch.surface.knots_v());
  double scale = 0.0, difference = 0.0;
  for (std::size_t p = 0; p < reference.control_points().size(); ++p) {
    scale = std::max(scale, reference.control_points()[p].norm());
    difference = std::max(
        difference, (reference.control_points()[p] - patch.surface.control_points()[p]).norm());
  }
  EXPECT_LE(difference, 1e-13 * scale);
  // Random sides are not compatible at the corners: the mismatches are those of the generic
  // diagnostic.
  std::array<double, 4> mismatch{};
  for (const spline::CoonsCornerMismatch& m : spline::coons_corner_mismatches(data)) {
    double& worst = mismatch[m.corner_u + 2 * m.corner_v];
    worst = std::max(worst, m.distance());
  }
  for (int corner = 0; corner < 4; ++corner) {
    EXPECT_GT(mismatch[corner], 1e-3);
    EXPECT_NEAR(patch.corner_mismatch[corner], mismatch[corner], 1e-12 * mismatch[corner]);
  }
}

}  // namespace
}  // namespace meshspline::coons
