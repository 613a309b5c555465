// The continuity report on surfaces with known answers, and on deliberately broken ones:
// every measure must flag the defect it is meant to see.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "analysis/test_patches.hpp"
#include "meshspline/continuity.hpp"
#include "meshspline/differential_geometry.hpp"
#include "meshspline/error.hpp"

namespace meshspline {
namespace {

using testing::Net;
using Vec = Eigen::Vector3d;

PatchSet set_of(const std::vector<BSplineSurface>& surfaces,
                std::vector<PatchAdjacency> adjacency = {}) {
  PatchSet set;
  for (const BSplineSurface& s : surfaces) set.patches.push_back(testing::patch_of(s));
  set.adjacency = std::move(adjacency);
  return set;
}

// Bilinear patch with corners origin, origin + du, origin + dv, origin + du + dv.
BSplineSurface parallelogram(const Vec& origin, const Vec& du, const Vec& dv) {
  return testing::bezier_patch({{origin, origin + dv}, {origin + du, origin + du + dv}});
}

double bounding_diagonal(const std::vector<BSplineSurface>& surfaces) {
  Vec low = Vec::Constant(1e300), high = Vec::Constant(-1e300);
  for (const BSplineSurface& s : surfaces) {
    for (const Vec& p : s.control_points()) {
      low = low.cwiseMin(p);
      high = high.cwiseMax(p);
    }
  }
  return (high - low).norm();
}

// A random bicubic split at u = 0.4 into two Bezier patches: C-infinity across the cut.
std::vector<BSplineSurface> split_pair() {
  const auto [left, right] = testing::split_u(testing::random_bicubic(7), 0.4);
  return {testing::bezier_patch(left), testing::bezier_patch(right)};
}

// The same bicubic split at u = 0.45 and v = 0.6: patches (low u, low v), (high u, low v),
// (low u, high v), (high u, high v).
std::vector<Net> split_four_nets() {
  const auto [left, right] = testing::split_u(testing::random_bicubic(11), 0.45);
  const auto [p0, p2] = testing::split_v(left, 0.6);
  const auto [p1, p3] = testing::split_v(right, 0.6);
  return {p0, p1, p2, p3};
}

std::vector<BSplineSurface> surfaces_of(const std::vector<Net>& nets) {
  std::vector<BSplineSurface> surfaces;
  for (const Net& n : nets) surfaces.push_back(testing::bezier_patch(n));
  return surfaces;
}

std::vector<PatchAdjacency> four_adjacency() {
  using S = PatchSide;
  return {testing::meet(0, S::kEast, 1, S::kWest), testing::meet(2, S::kEast, 3, S::kWest),
          testing::meet(0, S::kNorth, 2, S::kSouth), testing::meet(1, S::kNorth, 3, S::kSouth)};
}

// The group of corners at the centre of the four-patch split (corner 2 of patch 0).
const VertexContinuity& centre_vertex(const ContinuityReport& report) {
  for (const VertexContinuity& v : report.vertices) {
    for (const PatchCorner& c : v.corners) {
      if (c.patch.value == 0 && c.corner == 2) return v;
    }
  }
  throw std::runtime_error("no centre vertex");
}

TEST(Continuity, SmoothSurfaceCutInTwoMeasuresRoundingOnly) {
  const std::vector<BSplineSurface> surfaces = split_pair();
  const ContinuityReport report =
      check_continuity(set_of(surfaces, {testing::meet(0, PatchSide::kEast, 1, PatchSide::kWest)}));
  EXPECT_EQ(report.adjacency, AdjacencySource::kProvenance);
  ASSERT_EQ(report.boundaries.size(), 1u);
  const BoundaryContinuity& edge = report.boundaries[0];
  EXPECT_TRUE(edge.reversed);
  EXPECT_EQ(edge.samples, 33);
  EXPECT_EQ(edge.unmeasured_g1, 0);
  EXPECT_EQ(edge.unmeasured_g2, 0);
  EXPECT_LT(edge.max.g0, 1e-15);
  EXPECT_LT(edge.max.g1, 1e-13);
  EXPECT_LT(edge.max.g2_rel, 1e-12);
  EXPECT_EQ(report.unmatched.size(), 6u);
  ASSERT_EQ(report.vertices.size(), 2u);  // the two ends of the cut
  for (const VertexContinuity& v : report.vertices) {
    EXPECT_EQ(v.corners.size(), 2u);
    EXPECT_LT(v.spread.g0, 1e-15);
    EXPECT_LT(v.spread.g1, 1e-13);
    EXPECT_LT(v.spread.g2_rel, 1e-12);
  }
  EXPECT_TRUE(report.knot_lines.empty());
  EXPECT_NEAR(report.diagonal, bounding_diagonal(surfaces), 1e-15);
  EXPECT_EQ(report.maxima.g1.index, 0);
  EXPECT_FALSE(report.maxima.interior_g1.applies());
}

TEST(Continuity, MatcherFindsTheCutWithoutAdjacency) {
  const std::vector<BSplineSurface> surfaces = split_pair();
  const ContinuityReport sewn =
      check_continuity(set_of(surfaces, {testing::meet(0, PatchSide::kEast, 1, PatchSide::kWest)}));
  const ContinuityReport matched = check_continuity(set_of(surfaces));
  EXPECT_EQ(matched.adjacency, AdjacencySource::kGeometric);
  ASSERT_EQ(matched.boundaries.size(), 1u);
  const BoundaryContinuity& edge = matched.boundaries[0];
  EXPECT_EQ(edge.a.patch.value, 0);
  EXPECT_EQ(edge.a.side, PatchSide::kEast);
  EXPECT_EQ(edge.b.patch.value, 1);
  EXPECT_EQ(edge.b.side, PatchSide::kWest);
  EXPECT_TRUE(edge.reversed);
  EXPECT_EQ(edge.max.g1, sewn.boundaries[0].max.g1);
  EXPECT_EQ(edge.max.g2_rel, sewn.boundaries[0].max.g2_rel);
  EXPECT_EQ(matched.unmatched.size(), 6u);
  EXPECT_TRUE(matched.multiply_matched.empty());
}

TEST(Continuity, MatcherFindsTheFourBoundariesOfAFourWaySplit) {
  const ContinuityReport report = check_continuity(set_of(surfaces_of(split_four_nets())));
  std::vector<std::pair<int, int>> found;
  for (const BoundaryContinuity& b : report.boundaries) {
    found.emplace_back(4 * b.a.patch.value + static_cast<int>(b.a.side),
                       4 * b.b.patch.value + static_cast<int>(b.b.side));
    EXPECT_TRUE(b.reversed);
    EXPECT_LT(b.max.g0, 1e-15);
    EXPECT_LT(b.max.g1, 1e-13);
    EXPECT_LT(b.max.g2_rel, 1e-12);
  }
  std::vector<std::pair<int, int>> expected;
  for (const PatchAdjacency& a : four_adjacency()) {
    expected.emplace_back(4 * a.a.patch.value + static_cast<int>(a.a.side),
                          4 * a.b.patch.value + static_cast<int>(a.b.side));
  }
  std::sort(found.begin(), found.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(found, expected);
  EXPECT_EQ(report.unmatched.size(), 8u);
  ASSERT_EQ(report.vertices.size(), 5u);  // centre + four ends of the cuts
  const VertexContinuity& centre = centre_vertex(report);
  EXPECT_EQ(centre.corners.size(), 4u);
  EXPECT_LT(centre.spread.g0, 1e-15);
  EXPECT_LT(centre.spread.g1, 1e-13);
  EXPECT_LT(centre.spread.g2_rel, 1e-12);
  EXPECT_EQ(report.orientation_conflicts, 0);
}

TEST(Continuity, VertexSpreadFlagsAMovedCorner) {
  std::vector<Net> nets = split_four_nets();
  const double delta = 1e-4;
  nets[0][3][3].z() += delta;
  const std::vector<BSplineSurface> surfaces = surfaces_of(nets);
  const ContinuityReport report = check_continuity(set_of(surfaces, four_adjacency()));
  const double d = bounding_diagonal(surfaces);
  EXPECT_NEAR(centre_vertex(report).spread.g0, delta / d, 1e-12 * delta / d);
  EXPECT_NEAR(report.maxima.vertex_g0.value, delta / d, 1e-12 * delta / d);
  EXPECT_NEAR(report.maxima.g0.value, delta / d, 1e-12 * delta / d);
}

TEST(Continuity, VertexSpreadFlagsATiltedCornerNormal) {
  // Rotating patch 0 about its centre corner, around an axis in the tangent plane there,
  // turns its corner normal by exactly alpha.
  std::vector<Net> nets = split_four_nets();
  const BSplineSurface original = testing::bezier_patch(nets[0]);
  const SurfaceJet corner = surface_jet(original, 1.0, 1.0, KnotSide::kLeft, KnotSide::kLeft);
  const double alpha = 0.01;
  const Eigen::AngleAxisd rotation(alpha, corner.su.normalized());
  const Vec centre = nets[0][3][3];
  for (auto& row : nets[0]) {
    for (Vec& p : row) p = centre + rotation * (p - centre);
  }
  const ContinuityReport report = check_continuity(set_of(surfaces_of(nets), four_adjacency()));
  const VertexContinuity& v = centre_vertex(report);
  EXPECT_NEAR(v.spread.g1, alpha, 1e-12);
  EXPECT_LT(v.spread.g0, 1e-15);
  EXPECT_NEAR(report.maxima.vertex_g1.value, alpha, 1e-12);
}

TEST(Continuity, VertexSpreadFlagsACurvatureJumpWithTheSameNormal) {
  // The inner control point next to a corner changes S_uv there but not S_u, S_v.
  std::vector<Net> nets = split_four_nets();
  nets[0][2][2].z() += 0.05;
  const ContinuityReport report = check_continuity(set_of(surfaces_of(nets), four_adjacency()));
  const VertexContinuity& v = centre_vertex(report);
  EXPECT_LT(v.spread.g1, 1e-13);
  EXPECT_GT(v.spread.g2_rel, 1e-2);
  EXPECT_GT(report.maxima.g1.value, 1e-3);  // the cross-boundary tangents changed too
}

TEST(Continuity, ParabolicCylinderTangentToAPlaneHasRelativeG2JumpOne) {
  // Plane z = 0 for x in [-1, 0]; z = x^2 / (2 r) for x in [0, 1] (quadratic Bezier in x with
  // z coefficients 0, 0, 1 / (2 r)): G1 at the joint, curvature 1 / r on one side, 0 on the other.
  const double r = 0.5;
  const BSplineSurface plane = parallelogram(Vec(-1, 0, 0), Vec(1, 0, 0), Vec(0, 1, 0));
  const BSplineSurface cylinder =
      testing::bezier_patch({{Vec(0, 0, 0), Vec(0, 1, 0)},
                             {Vec(0.5, 0, 0), Vec(0.5, 1, 0)},
                             {Vec(1, 0, 1 / (2 * r)), Vec(1, 1, 1 / (2 * r))}});
  const ContinuityReport report = check_continuity(
      set_of({plane, cylinder}, {testing::meet(0, PatchSide::kEast, 1, PatchSide::kWest)}));
  ASSERT_EQ(report.boundaries.size(), 1u);
  const BoundaryContinuity& edge = report.boundaries[0];
  EXPECT_EQ(edge.max.g0, 0.0);
  EXPECT_LT(edge.max.g1, 1e-15);
  EXPECT_NEAR(edge.max.g2_abs, 1 / r, 1e-12);
  EXPECT_NEAR(edge.max.g2_rel, 1.0, 1e-12);  // 1/r > 1/D here
  EXPECT_GT(1 / r, 1 / report.diagonal);
  for (const VertexContinuity& v : report.vertices) {
    EXPECT_NEAR(v.spread.g2_abs, 1 / r, 1e-12);
    EXPECT_LT(v.spread.g1, 1e-15);
  }
}

TEST(Continuity, KinkOfKnownAngleIsReportedExactly) {
  const double theta = 0.3;
  const BSplineSurface plane = parallelogram(Vec(-1, 0, 0), Vec(1, 0, 0), Vec(0, 1, 0));
  const BSplineSurface turned =
      parallelogram(Vec(0, 0, 0), Vec(std::cos(theta), 0, std::sin(theta)), Vec(0, 1, 0));
  const ContinuityReport report = check_continuity(
      set_of({plane, turned}, {testing::meet(0, PatchSide::kEast, 1, PatchSide::kWest)}));
  ASSERT_EQ(report.boundaries.size(), 1u);
  EXPECT_NEAR(report.boundaries[0].max.g1, theta, 1e-12);
  EXPECT_NEAR(report.maxima.g1.value, theta, 1e-12);
  EXPECT_LT(report.boundaries[0].max.g2_abs, 1e-12);
  EXPECT_EQ(report.boundaries[0].max.g0, 0.0);
  for (const VertexContinuity& v : report.vertices) EXPECT_NEAR(v.spread.g1, theta, 1e-12);
  const nlohmann::json json = nlohmann::json::parse(to_json(report));
  EXPECT_NEAR(json["g1_max_rad"].get<double>(), theta, 1e-12);
  EXPECT_EQ(json["worst"]["g1"]["a"]["side"], "east");
  EXPECT_EQ(json["worst"]["g1"]["b"]["patch"], 1);
}

TEST(Continuity, GapOfKnownSizeIsReportedRelativeToTheDiagonal) {
  const double delta = 1e-3;
  const BSplineSurface plane = parallelogram(Vec(-1, 0, 0), Vec(1, 0, 0), Vec(0, 1, 0));
  const BSplineSurface lifted = parallelogram(Vec(0, 0, delta), Vec(1, 0, 0), Vec(0, 1, 0));
  const PatchSet set =
      set_of({plane, lifted}, {testing::meet(0, PatchSide::kEast, 1, PatchSide::kWest)});
  const ContinuityReport report = check_continuity(set);
  const double d = std::sqrt(4 + 1 + delta * delta);
  EXPECT_NEAR(report.diagonal, d, 1e-15);
  EXPECT_NEAR(report.maxima.g0.value, delta / d, 1e-15);
  EXPECT_LT(report.maxima.g1.value, 1e-15);
  EXPECT_NEAR(report.maxima.vertex_g0.value, delta / d, 1e-15);
  // Without adjacency the two sides are too far apart to match.
  ContinuityOptions options;
  options.adjacency = AdjacencySource::kGeometric;
  const ContinuityReport matched = check_continuity(set, options);
  EXPECT_TRUE(matched.boundaries.empty());
  EXPECT_EQ(matched.unmatched.size(), 8u);
  EXPECT_FALSE(matched.maxima.g0.applies());
}

TEST(Continuity, FullMultiplicityKnotCreaseIsFoundInsideThePatch) {
  // Cubic in u with knot 0.5 of multiplicity 3: the left piece lies in z = 0, the right one is
  // turned by theta about the y axis, so the crease angle along u = 0.5 is theta.
  const double theta = 0.4;
  const Vec turned(std::cos(theta), 0, std::sin(theta));
  const std::vector<Vec> profile = {Vec(-1.5, 0, 0), Vec(-1, 0, 0), Vec(-0.5, 0, 0), Vec(0, 0, 0),
                                    0.5 * turned,    1.0 * turned,  1.5 * turned};
  std::vector<Vec> points;
  for (const Vec& p : profile) {
    points.push_back(p);
    points.push_back(p + Vec(0, 1, 0));
  }
  const BSplineSurface creased(3, 1, {0, 0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1, 1}, {0, 0, 1, 1}, 7, 2,
                               points);
  const ContinuityReport report = check_continuity(set_of({creased}));
  ASSERT_EQ(report.knot_lines.size(), 1u);
  const KnotLineContinuity& line = report.knot_lines[0];
  EXPECT_EQ(line.direction, 0);
  EXPECT_EQ(line.knot, 0.5);
  EXPECT_EQ(line.multiplicity, 3);
  EXPECT_NEAR(line.max.g1, theta, 1e-12);
  EXPECT_LT(line.max.g0, 1e-15);
  EXPECT_NEAR(report.maxima.interior_g1.value, theta, 1e-12);
  EXPECT_TRUE(report.boundaries.empty());
  EXPECT_EQ(report.unmatched.size(), 4u);
}

// Quadratic in u on knots 0 0 0 0.5 1 1 1 with x = u (coefficients at the Greville abscissae
// 0, 0.25, 0.75, 1), y = v and z coefficients z_coefficients.
BSplineSurface quadratic_profile(const std::array<double, 4>& z_coefficients) {
  const double greville[4] = {0, 0.25, 0.75, 1};
  std::vector<Vec> points;
  for (int i = 0; i < 4; ++i) {
    points.push_back(Vec(greville[i], 0, z_coefficients[i]));
    points.push_back(Vec(greville[i], 1, z_coefficients[i]));
  }
  return BSplineSurface(2, 1, {0, 0, 0, 0.5, 1, 1, 1}, {0, 0, 1, 1}, 4, 2, points);
}

TEST(Continuity, C1KnotWithCurvatureJumpIsMeasured) {
  // z coefficients (0, 0, 0, c): z = 0 left of 0.5 and 4 c (u - 0.5)^2 right of it, so z' is
  // continuous (0) and the curvature jumps from 0 to z'' = 8 c.
  const double c = 0.1;
  const ContinuityReport report = check_continuity(set_of({quadratic_profile({0, 0, 0, c})}));
  ASSERT_EQ(report.knot_lines.size(), 1u);
  EXPECT_EQ(report.knot_lines[0].multiplicity, 1);
  EXPECT_LT(report.knot_lines[0].max.g1, 1e-15);
  EXPECT_NEAR(report.knot_lines[0].max.g2_abs, 8 * c, 1e-12);
  // z = u^2 (blossom coefficients 0, 0, 0.5, 1) is one polynomial across the knot.
  const ContinuityReport smooth = check_continuity(set_of({quadratic_profile({0, 0, 0.5, 1})}));
  ASSERT_EQ(smooth.knot_lines.size(), 1u);
  EXPECT_LT(smooth.knot_lines[0].max.g1, 1e-14);
  EXPECT_LT(smooth.knot_lines[0].max.g2_rel, 1e-12);
}

TEST(Continuity, KnotsLeavingC2AreNotKnotLines) {
  std::vector<Vec> points;
  for (int i = 0; i < 5; ++i) {
    points.push_back(Vec(i, 0, (i % 2) * 0.3));
    points.push_back(Vec(i, 1, 0));
  }
  const BSplineSurface cubic(3, 1, {0, 0, 0, 0, 0.5, 1, 1, 1, 1}, {0, 0, 1, 1}, 5, 2, points);
  const ContinuityReport report = check_continuity(set_of({cubic}));
  EXPECT_TRUE(report.knot_lines.empty());
  EXPECT_FALSE(report.maxima.interior_g2_rel.applies());
  const nlohmann::json json = nlohmann::json::parse(to_json(report));
  EXPECT_TRUE(json["interior_g2_max_rel"].is_null());
}

TEST(Continuity, CollapsedSideIsDegenerateAndItsEndsUseTheLimitNormal) {
  // Triangle T(u, v) = v (2u - 1, 1, 0): the south side is the point 0. Parallelogram Q meets
  // T's east side (0,0,0)-(1,1,0) with its west side.
  const BSplineSurface triangle =
      testing::bezier_patch({{Vec(0, 0, 0), Vec(-1, 1, 0)}, {Vec(0, 0, 0), Vec(1, 1, 0)}});
  const BSplineSurface quad = parallelogram(Vec(0, 0, 0), Vec(1, -1, 0), Vec(1, 1, 0));
  const ContinuityReport report = check_continuity(set_of({triangle, quad}));
  ASSERT_EQ(report.degenerate.size(), 1u);
  EXPECT_EQ(report.degenerate[0].patch.value, 0);
  EXPECT_EQ(report.degenerate[0].side, PatchSide::kSouth);
  EXPECT_EQ(report.unmatched.size(), 5u);
  ASSERT_EQ(report.boundaries.size(), 1u);
  const BoundaryContinuity& edge = report.boundaries[0];
  EXPECT_EQ(edge.unmeasured_g1, 0);  // the apex has a limit normal
  EXPECT_EQ(edge.unmeasured_g2, 1);  // but no curvature from this parametrization
  EXPECT_LT(edge.max.g1, 1e-15);
  const VertexContinuity* apex = nullptr;
  for (const VertexContinuity& v : report.vertices) {
    if (v.position.norm() == 0) apex = &v;
  }
  ASSERT_NE(apex, nullptr);
  EXPECT_EQ(apex->corners.size(), 3u);  // T's corners 0 and 1, Q's corner 0
  EXPECT_EQ(apex->unmeasured_g1, 0);
  EXPECT_EQ(apex->unmeasured_g2, 2);
  EXPECT_LT(apex->spread.g1, 1e-15);
}

TEST(Continuity, InteriorKnotOfMultiplicityDegreePlusOneShowsItsGap) {
  // Cubic in u with knot 0.5 repeated 4 times: the pieces left and right of it are separate
  // Bezier curves, here apart by delta in z at the knot.
  const double delta = 0.01;
  const double x[8] = {0, 1 / 6.0, 1 / 3.0, 0.5, 0.5, 2 / 3.0, 5 / 6.0, 1};
  std::vector<Vec> points;
  for (int i = 0; i < 8; ++i) {
    const Vec p(x[i], 0, i >= 4 ? delta : 0.0);
    points.push_back(p);
    points.push_back(p + Vec(0, 1, 0));
  }
  const BSplineSurface torn(3, 1, {0, 0, 0, 0, 0.5, 0.5, 0.5, 0.5, 1, 1, 1, 1}, {0, 0, 1, 1}, 8, 2,
                            points);
  const ContinuityReport report = check_continuity(set_of({torn}));
  ASSERT_EQ(report.knot_lines.size(), 1u);
  EXPECT_EQ(report.knot_lines[0].multiplicity, 4);
  EXPECT_NEAR(report.maxima.interior_g0.value, delta / report.diagonal, 1e-15);
}

// A Mobius band of n bilinear quads: consecutive quads meet t to 1 - t, but the last meets
// the first t to t, so no orientation of the patches is consistent with all n boundaries.
std::vector<BSplineSurface> mobius_band(int n) {
  std::vector<Vec> a, b;
  for (int k = 0; k <= n; ++k) {
    const double phi = 2 * std::numbers::pi * k / n;
    const Vec centre(std::cos(phi), std::sin(phi), 0);
    const Vec width = 0.3 * (std::cos(phi / 2) * centre + std::sin(phi / 2) * Vec::UnitZ());
    a.push_back(centre + width);
    b.push_back(centre - width);
  }
  std::vector<BSplineSurface> band;
  for (int k = 0; k < n; ++k) {
    band.push_back(testing::bezier_patch({{b[k], a[k]}, {b[k + 1], a[k + 1]}}));
  }
  return band;
}

TEST(Continuity, MobiusBandHasOneOrientationConflict) {
  const ContinuityReport report = check_continuity(set_of(mobius_band(8)));
  ASSERT_EQ(report.boundaries.size(), 8u);
  int forward = 0;
  for (const BoundaryContinuity& b : report.boundaries) forward += b.reversed ? 0 : 1;
  EXPECT_EQ(forward, 1);
  EXPECT_EQ(report.orientation_conflicts, 1);
  EXPECT_EQ(report.unmatched.size(), 16u);
}

TEST(Continuity, ThreeSidesOnOneLineAreMultiplyMatched) {
  const BSplineSurface a = parallelogram(Vec(-1, 0, 0), Vec(1, 0, 0), Vec(0, 1, 0));
  const BSplineSurface b = parallelogram(Vec(0, 0, 0), Vec(1, 0, 0), Vec(0, 1, 0));
  const BSplineSurface fin = parallelogram(Vec(0, 0, 0), Vec(0, 0, 1), Vec(0, 1, 0));
  const ContinuityReport report = check_continuity(set_of({a, b, fin}));
  EXPECT_TRUE(report.boundaries.empty());
  ASSERT_EQ(report.multiply_matched.size(), 3u);
  EXPECT_EQ(report.multiply_matched[0].side, PatchSide::kEast);
  EXPECT_EQ(report.multiply_matched[1].side, PatchSide::kWest);
  EXPECT_EQ(report.multiply_matched[2].side, PatchSide::kWest);
  EXPECT_EQ(report.unmatched.size(), 9u);
}

TEST(Continuity, OppositelyOrientedNeighbourIsMatchedForwardAndFlipped) {
  // b runs u from x = 1 to x = 0, so its normal points down and its east side meets a's east
  // side t to t. The kink angle is still measured against the consistently oriented normal.
  const double theta = 0.25;
  const Vec turned(std::cos(theta), 0, std::sin(theta));
  const BSplineSurface a = parallelogram(Vec(-1, 0, 0), Vec(1, 0, 0), Vec(0, 1, 0));
  const BSplineSurface b = parallelogram(turned, -turned, Vec(0, 1, 0));
  const ContinuityReport report = check_continuity(set_of({a, b}));
  ASSERT_EQ(report.boundaries.size(), 1u);
  EXPECT_FALSE(report.boundaries[0].reversed);
  EXPECT_EQ(report.boundaries[0].b.side, PatchSide::kEast);
  EXPECT_NEAR(report.boundaries[0].max.g1, theta, 1e-12);
  EXPECT_EQ(report.orientation_conflicts, 0);
  for (const VertexContinuity& v : report.vertices) EXPECT_NEAR(v.spread.g1, theta, 1e-12);
  // Claiming the usual orientation (t meets 1 - t) for the same sides gives a large gap.
  const ContinuityReport claimed =
      check_continuity(set_of({a, b}, {testing::meet(0, PatchSide::kEast, 1, PatchSide::kEast)}));
  EXPECT_NEAR(claimed.maxima.g0.value, 1 / claimed.diagonal, 1e-12);
}

// Mesh vertices of the four-way split: the 9 points of the original bicubic at the cut
// parameters, with its normals.
struct GridVertices {
  std::vector<Vec> positions;
  std::vector<Vec> normals;
};
GridVertices grid_vertices() {
  const BSplineSurface original = testing::bezier_patch(testing::random_bicubic(11));
  GridVertices grid;
  for (double v : {0.0, 0.6, 1.0}) {
    for (double u : {0.0, 0.45, 1.0}) {
      const SurfaceJet jet =
          surface_jet(original, u, v, u == 1 ? KnotSide::kLeft : KnotSide::kRight,
                      v == 1 ? KnotSide::kLeft : KnotSide::kRight);
      grid.positions.push_back(jet.point);
      grid.normals.push_back(*unit_normal(jet));
    }
  }
  return grid;
}

TEST(Continuity, InterpolationMeasuresVertexDistanceAndNormalAngle) {
  const PatchSet set = set_of(surfaces_of(split_four_nets()), four_adjacency());
  GridVertices grid = grid_vertices();
  const ContinuityReport exact = check_continuity(set, grid.positions, grid.normals);
  ASSERT_TRUE(exact.interpolation.has_value());
  EXPECT_EQ(exact.interpolation->vertices, 9);
  EXPECT_LT(exact.interpolation->position_max, 1e-15);
  EXPECT_TRUE(exact.interpolation->has_normals);
  EXPECT_LT(exact.interpolation->normal_max, 1e-13);

  const double delta = 1e-5;
  grid.positions[4].z() += delta;
  const double beta = 0.02;
  const Vec axis = grid.normals[2].cross(Vec(1, 0, 0)).normalized();
  grid.normals[2] = Eigen::AngleAxisd(beta, axis) * grid.normals[2];
  const ContinuityReport moved = check_continuity(set, grid.positions, grid.normals);
  EXPECT_NEAR(moved.interpolation->position_max, delta / moved.diagonal, 1e-9 * delta);
  EXPECT_EQ(moved.interpolation->position_worst.value, 4);
  EXPECT_NEAR(moved.interpolation->normal_max, beta, 1e-12);
  EXPECT_EQ(moved.interpolation->normal_worst.value, 2);
}

TEST(Continuity, InterpolationUsesTheCornersThatNameTheVertex) {
  // Corner 0 of patch 0 claims mesh vertex 0, which the mesh puts somewhere else: the distance
  // is measured to that corner, not to whatever corner lies nearest.
  PatchSet set = set_of(surfaces_of(split_four_nets()), four_adjacency());
  set.patches[0].corners[0] = VertexId(0);
  GridVertices grid = grid_vertices();
  std::swap(grid.positions[0], grid.positions[8]);
  const ContinuityReport report = check_continuity(set, grid.positions, {});
  const double expected = (grid.positions[0] - grid.positions[8]).norm() / report.diagonal;
  EXPECT_NEAR(report.interpolation->position_max, expected, 1e-14);
  EXPECT_EQ(report.interpolation->position_worst.value, 0);
  EXPECT_FALSE(report.interpolation->has_normals);
  const nlohmann::json json = nlohmann::json::parse(to_json(report));
  EXPECT_TRUE(json["interp_normal_max_rad"].is_null());

  set.patches[1].corners[2] = VertexId(9);
  EXPECT_THROW(check_continuity(set, grid.positions, {}), InputError);
}

TEST(Continuity, RejectsBadOptionsAndAdjacency) {
  const PatchSet set = set_of(split_pair());
  ContinuityOptions options;
  options.samples = 1;
  EXPECT_THROW(check_continuity(set, options), InputError);
  options = {};
  options.match_tolerance = 0;
  EXPECT_THROW(check_continuity(set, options), InputError);
  PatchSet wrong = set;
  wrong.adjacency.push_back(testing::meet(0, PatchSide::kEast, 5, PatchSide::kWest));
  EXPECT_THROW(check_continuity(wrong), InputError);
  PatchSet empty_patch = set;
  empty_patch.patches.push_back(Patch{});
  EXPECT_THROW(check_continuity(empty_patch), InputError);
  const std::vector<Vec> positions(3, Vec::Zero()), normals(2, Vec::UnitZ());
  EXPECT_THROW(check_continuity(set, positions, normals), InputError);
}

TEST(Continuity, ResultsDoNotDependOnTheThreadCount) {
  // An 8 x 8 split of a bicubic: 64 patches found by the matcher.
  std::vector<BSplineSurface> surfaces;
  Net rest_u = testing::random_bicubic(5);
  for (int i = 0; i < 8; ++i) {
    auto [column, next_u] = testing::split_u(rest_u, 1.0 / (8 - i));
    rest_u = next_u;
    for (int j = 0; j < 8; ++j) {
      auto [piece, next_v] = testing::split_v(column, 1.0 / (8 - j));
      column = next_v;
      surfaces.push_back(testing::bezier_patch(piece));
    }
  }
  const PatchSet set = set_of(surfaces);
  std::string serial, parallel;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    serial = to_json(check_continuity(set));
  }
  {
    tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
    parallel = to_json(check_continuity(set));
  }
  EXPECT_EQ(serial, parallel);
  const nlohmann::json json = nlohmann::json::parse(serial);
  EXPECT_EQ(json["shared_edges"], 2 * 8 * 7);
  EXPECT_EQ(json["unmatched_boundaries"], 4 * 8);
  EXPECT_LT(json["g2_max_rel"].get<double>(), 1e-10);
}

TEST(ContinuityJson, HasTheKeysOfTheNote) {
  const ContinuityReport report = check_continuity(set_of(split_pair()));
  const nlohmann::json json = nlohmann::json::parse(to_json(report));
  for (const char* key : {"patches", "shared_edges", "unmatched_boundaries", "g0_max", "g1_max_rad",
                          "g2_max_abs", "g2_max_rel", "vertex_g0_max", "vertex_g1_max_rad",
                          "vertex_g2_max_rel", "interior_g1_max_rad", "interior_g2_max_rel",
                          "interp_pos_max", "interp_normal_max_rad", "worst", "edges"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_EQ(json["patches"], 2);
  EXPECT_EQ(json["shared_edges"], 1);
  EXPECT_EQ(json["unmatched_boundaries"], 6);
  EXPECT_TRUE(json["g0_max"].is_number());
  EXPECT_TRUE(json["interp_pos_max"].is_null());
  EXPECT_TRUE(json["interior_g1_max_rad"].is_null());
  EXPECT_EQ(json["edges"].size(), 1u);
  EXPECT_EQ(json["edges"][0]["g1_rad"].get<double>(), report.boundaries[0].max.g1);
}

}  // namespace
}  // namespace meshspline
