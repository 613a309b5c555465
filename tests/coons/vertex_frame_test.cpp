#include "coons/vertex_frame.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <utility>

#include "coons/sphere_star.hpp"
#include "coons/torus_grid.hpp"
#include "meshspline/error.hpp"

namespace meshspline::coons {
namespace {

using Eigen::Vector3d;

constexpr TangentOptions kClassic{TangentMethod::classic, 0.5, TangentLength::projection};
constexpr TangentOptions kRevolution{TangentMethod::revolution, 0.5, TangentLength::projection};
constexpr TangentOptions kClassicChord{TangentMethod::classic, 0.5, TangentLength::chord};
constexpr TangentOptions kRevolutionChord{TangentMethod::revolution, 0.5, TangentLength::chord};

double angle(const Vector3d& a, const Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

TEST(VertexFrame, TangentsAreOrthogonalToTheNormalForBothMethods) {
  const testing::TorusGrid torus{2.0, 1.0, 0.3};
  for (const TangentOptions& options : {kClassic, kRevolution}) {
    for (double v : {0.0, 0.7, 1.6, 3.0}) {
      const VertexFrame frame = vertex_frame(torus.star(0.4, v), options);
      for (const Vector3d& tangent : frame.tangents) {
        EXPECT_LE(std::abs(tangent.dot(frame.normal)), 1e-15 * tangent.norm());
      }
    }
  }
}

TEST(VertexFrame, PrescribedNormalIsUsedNormalized) {
  VertexStar star{Vector3d::Zero(),
                  {{1, 0, 0.1}, {0, 1, 0.2}, {-1, 0, 0.1}, {0, -1, 0.3}},
                  Vector3d(0.1, 0.0, 2.0)};
  const VertexFrame frame = vertex_frame(star, kClassic);
  EXPECT_LE((frame.normal - Vector3d(0.1, 0.0, 2.0).normalized()).norm(), 1e-16);
  EXPECT_LE(std::abs(frame.tangents[0].dot(frame.normal)), 1e-16);
}

// Sec. 4 normal formula: exact on the symmetric torus grid star; on irregular sphere stars of
// valence 3..8 it converges under refinement h, h/2, h/4.
TEST(VertexFrame, NormalFormulaConverges) {
  const testing::TorusGrid torus{2.0, 1.0, 0.05};
  EXPECT_LT(angle(vertex_normal(torus.star(0.3, 0.7)), torus.normal(0.3, 0.7)), 1e-14);
  for (int valence = 3; valence <= 8; ++valence) {
    double previous = 0.0;
    for (int level = 0; level < 3; ++level) {
      const testing::SphereStar sphere{valence, 0.2 / (1 << level)};
      const double error = angle(vertex_normal(sphere.star()), sphere.centre_point);
      std::printf("valence %d h=%.4f normal angle %.3e\n", valence, sphere.h, error);
      if (level > 0) {
        EXPECT_GT(std::log2(previous / error), 0.9);
      }
      previous = error;
    }
  }
}

// Eq. 10 tangents against the exact edge-curve derivatives h X_u, h X_v on the torus.
TEST(VertexFrame, ClassicTangentsConvergeOnATorus) {
  double previous = 0.0;
  for (int level = 0; level < 3; ++level) {
    const testing::TorusGrid torus{2.0, 1.0, 0.2 / (1 << level)};
    const double u = 0.3, v = 0.7;
    const VertexFrame frame = vertex_frame(torus.star(u, v), kClassic);
    double error = 0.0;
    for (int i = 0; i < 4; ++i) {
      const Vector3d exact = torus.edge_tangent(u, v, i);
      error = std::max(error, (frame.tangents[i] - exact).norm() / exact.norm());
    }
    std::printf("h=%.4f tangent relative error %.3e\n", torus.h, error);
    if (level > 0) {
      EXPECT_GT(std::log2(previous / error), 0.9);
    }
    previous = error;
  }
  EXPECT_LT(previous, 0.02);
}

// Fig. 8-9: on a surface of revolution the revolution method puts the tangents of the edges
// along the parallel circle exactly on the circle's tangent; the classic projection tilts them.
TEST(VertexFrame, RevolutionTangentsFollowTheParallelCircle) {
  double previous_magnitude = 0.0;
  for (int level = 0; level < 3; ++level) {
    const testing::TorusGrid torus{2.0, 1.0, 0.2 / (1 << level)};
    const double u = 0.3, v = 0.7;
    const VertexFrame revolution = vertex_frame(torus.star(u, v), kRevolution);
    const VertexFrame classic = vertex_frame(torus.star(u, v), kClassic);
    double revolution_angle = 0.0, classic_angle = 0.0, magnitude = 0.0;
    for (int i : {0, 2}) {
      const Vector3d exact = torus.edge_tangent(u, v, i);
      revolution_angle = std::max(revolution_angle, angle(revolution.tangents[i], exact));
      classic_angle = std::max(classic_angle, angle(classic.tangents[i], exact));
      magnitude = std::max(magnitude, std::abs(revolution.tangents[i].norm() / exact.norm() - 1));
    }
    for (int i : {1, 3}) {
      EXPECT_EQ(revolution.tangents[i], classic.tangents[i]);
    }
    std::printf(
        "h=%.4f parallel-circle tangent angle: revolution %.3e, classic %.3e; "
        "revolution length error %.3e\n",
        torus.h, revolution_angle, classic_angle, magnitude);
    EXPECT_LT(revolution_angle, 1e-13);
    EXPECT_GT(classic_angle, 1e3 * std::max(revolution_angle, 1e-16));
    if (level > 0) {
      EXPECT_GT(std::log2(previous_magnitude / magnitude), 1.9);
    }
    previous_magnitude = magnitude;
  }
}

TEST(VertexFrame, ChordLengthKeepsTheDirectionsAndTakesTheEdgeLength) {
  const testing::TorusGrid torus{2.0, 1.0, 0.3};
  const VertexStar star = torus.star(0.4, 0.7);
  for (const auto& [projected, chord] :
       {std::pair{kClassic, kClassicChord}, std::pair{kRevolution, kRevolutionChord}}) {
    const VertexFrame a = vertex_frame(star, projected);
    const VertexFrame b = vertex_frame(star, chord);
    for (int i = 0; i < 4; ++i) {
      const double length = (star.neighbours[i] - star.position).norm();
      EXPECT_LE(std::abs(b.tangents[i].norm() - length), 1e-15 * length);
      EXPECT_LE(angle(a.tangents[i], b.tangents[i]), 1e-15);
      EXPECT_LE(std::abs(b.tangents[i].dot(b.normal)), 1e-15 * length);
    }
  }
}

// Eq. 11 makes the normal curvature along V_i 2 |(v_i - v) . N| / |V_i|^2. On the unit sphere
// with the exact normal, (v_i - v) . N = -|v_i - v|^2 / 2 for any neighbour at geodesic distance
// d, and the projected edge is the chord times cos(d / 2): with chord lengths the curvature is
// exactly 1, with the Eq. 10 lengths it is 1 / cos^2(d / 2).
TEST(VertexFrame, ChordLengthsMakeTheEq11CurvatureExactOnASphere) {
  for (int valence = 3; valence <= 8; ++valence) {
    const testing::SphereStar sphere{valence, 0.3};
    VertexStar star = sphere.star();
    star.prescribed_normal = sphere.centre_point;
    const VertexFrame projected = vertex_frame(star, kClassic);
    const VertexFrame chord = vertex_frame(star, kClassicChord);
    for (int i = 0; i < valence; ++i) {
      const Vector3d edge = star.neighbours[i] - star.position;
      const double normal_part = 2.0 * std::abs(edge.dot(sphere.centre_point));
      const double half = sphere.h * sphere.rho(i) / 2.0;
      EXPECT_NEAR(normal_part / chord.tangents[i].squaredNorm(), 1.0, 1e-13);
      EXPECT_NEAR(normal_part / projected.tangents[i].squaredNorm(),
                  1.0 / (std::cos(half) * std::cos(half)), 1e-13);
    }
  }
}

// Against the exact derivative h X_u of the parallel circle (length: ring radius x step angle)
// the Eq. 10 length after the revolution projection is short by sin(h) / h, the chord by
// sin(h / 2) / (h / 2): a quarter of the error.
TEST(VertexFrame, ChordLengthsAreCloserToTheTorusTangentsThanProjections) {
  for (int level = 0; level < 3; ++level) {
    const testing::TorusGrid torus{2.0, 1.0, 0.4 / (1 << level)};
    const double u = 0.3, v = 0.7;
    const VertexFrame projected = vertex_frame(torus.star(u, v), kRevolution);
    const VertexFrame chord = vertex_frame(torus.star(u, v), kRevolutionChord);
    for (int i = 0; i < 4; ++i) {
      const double exact = torus.edge_tangent(u, v, i).norm();
      const double projected_error = std::abs(projected.tangents[i].norm() / exact - 1);
      const double chord_error = std::abs(chord.tangents[i].norm() / exact - 1);
      if (i % 2 == 0) {
        EXPECT_NEAR(projected_error, 1 - std::sin(torus.h) / torus.h, 1e-12);
        EXPECT_NEAR(chord_error, 1 - std::sin(torus.h / 2) / (torus.h / 2), 1e-12);
      }
      std::printf("h=%.3f edge %d length error: projected %.3e, chord %.3e\n", torus.h, i,
                  projected_error, chord_error);
      EXPECT_LT(chord_error, 0.3 * projected_error);
    }
  }
}

// catmark_lefthanded mesh vertex 101 (file coordinates): a valence-4 star whose opposite edges
// are not opposite (edges 0 and 2 meet at 90 degrees), so that all four edges pass the threshold
// |[[T_i]] . l| > h (0.66, 0.998, 0.64, 0.999). Projecting them all with N-hat folded the star
// (tangent angles -8.6, 8.6, 171.4, -171.4 degrees); the frame uses Eq. 10 there.
TEST(VertexFrame, RevolutionIsNotUsedWhereTheStarIsNotTwoCircles) {
  const Vector3d v(0.055518, 0.064988, -0.001906);
  const VertexStar star{v,
                        {{0.055514, 0.129526, -0.001906},
                         {0.036900, 0.082024, -0.012886},
                         {-0.024416, 0.064949, -0.001906},
                         {0.065703, 0.053455, 0.004795}},
                        {}};
  EXPECT_EQ(vertex_frame(star, kRevolution).tangents, vertex_frame(star, kClassic).tangents);
  EXPECT_EQ(vertex_frame(star, kRevolutionChord).tangents,
            vertex_frame(star, kClassicChord).tangents);
}

TEST(VertexFrame, RevolutionFallsBackToClassicWhereUndefinedOrNotValenceFour) {
  const VertexStar flat{Vector3d::Zero(), {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}}, {}};
  EXPECT_EQ(vertex_frame(flat, kRevolution).tangents, vertex_frame(flat, kClassic).tangents);
  const VertexStar five{
      Vector3d::Zero(),
      {{1, 0, 0.2}, {0.3, 1, 0.1}, {-1, 0.5, 0.3}, {-0.6, -1, 0.2}, {0.7, -0.9, 0}},
      {}};
  EXPECT_EQ(vertex_frame(five, kRevolution).tangents, vertex_frame(five, kClassic).tangents);
}

// The tangents of a star with a prescribed normal N spread its corner angles a_i (between edges
// i and i + 1, in space): V_i orthogonal to N, of the chord's length, and V_i to V_{i+1} turning
// 2 pi a_i / sum a counter-clockwise around N.
void expect_corner_angles_spread(const VertexStar& star, const VertexFrame& frame) {
  const Vector3d normal = *star.prescribed_normal;
  const std::size_t n = star.neighbours.size();
  std::vector<double> corner(n);
  double total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    corner[i] = angle(star.neighbours[i], star.neighbours[(i + 1) % n]);
    total += corner[i];
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vector3d& vi = frame.tangents[i];
    const Vector3d& vj = frame.tangents[(i + 1) % n];
    EXPECT_NEAR(vi.dot(normal), 0.0, 1e-15);
    EXPECT_NEAR(vi.norm(), star.neighbours[i].norm(), 1e-14);
    const double turn = std::atan2(normal.dot(vi.cross(vj)), vi.dot(vj));
    EXPECT_NEAR(turn, 2 * std::numbers::pi * corner[i] / total, 1e-12) << i;
  }
}

// The default tangents, on a star that is not folded: one edge falls steeply (its corners are
// 65.9 and 114.1 degrees in space, 45 and 135 projected). The spread tangents keep the corner
// angles (here they sum to 2 pi already), where Eq. 10 keeps the projected 45.
TEST(VertexFrame, SpreadTangentsTurnByTheCornerAnglesInProportion) {
  const VertexStar star{
      Vector3d::Zero(),
      {Vector3d(1, 0, 0), Vector3d(1, 1, -2), Vector3d(-1, 0, 0), Vector3d(0, -1, 0)},
      Vector3d(0, 0, 1)};
  const TangentOptions defaults;
  ASSERT_EQ(defaults.method, TangentMethod::spread);
  const VertexFrame spread = vertex_frame(star, defaults);
  expect_corner_angles_spread(star, spread);
  EXPECT_GT(angle(spread.tangents[0], spread.tangents[1]), 1.3 * std::numbers::pi / 4);
  EXPECT_NEAR(
      angle(vertex_frame(star, kClassic).tangents[0], vertex_frame(star, kClassic).tangents[1]),
      std::numbers::pi / 4, 1e-15);
}

// A saddle-like star whose edge 2 folds back over edge 1 in projection (their projections are
// 10 degrees clockwise) still winds once: even the classic tangents spread the 3D corner angles,
// with the chord lengths.
TEST(VertexFrame, FoldedStarGetsItsCornerAnglesSpread) {
  const auto at = [](double degrees, double z) {
    const double a = degrees * std::numbers::pi / 180.0;
    return Vector3d(std::cos(a), std::sin(a), z);
  };
  const VertexStar folded{Vector3d::Zero(),
                          {at(0, 0), at(100, 0), 0.3 * at(90, 3), at(200, 0), at(280, 0)},
                          Vector3d(0, 0, 1)};
  expect_corner_angles_spread(folded, vertex_frame(folded, kClassic));
}

// A star whose projection winds twice around the normal (corner angles of 120 degrees, 720 in
// all) gets the corner angles spread: once around, 60 degrees apart.
TEST(VertexFrame, StarWindingTwiceIsSpreadOnce) {
  VertexStar twice{Vector3d::Zero(), {}, Vector3d(0, 0, 1)};
  for (int i = 0; i < 6; ++i) {
    const double a = 4.0 * std::numbers::pi * i / 6.0;
    twice.neighbours.emplace_back(std::cos(a), std::sin(a), 0.0);
  }
  const VertexFrame frame = vertex_frame(twice, kClassic);
  for (int i = 0; i < 6; ++i) {
    const Vector3d& vi = frame.tangents[i];
    const Vector3d& vj = frame.tangents[(i + 1) % 6];
    EXPECT_NEAR(std::atan2(vi.cross(vj).z(), vi.dot(vj)), std::numbers::pi / 3, 1e-12) << i;
  }
}

TEST(VertexFrame, BadStarsAreInputErrors) {
  const VertexStar two{Vector3d::Zero(), {{1, 0, 0}, {-1, 0, 0}}, {}};
  EXPECT_THROW(vertex_frame(two, kClassic), InputError);
  // T-corner: tangents of edges 0 and 1 opposite.
  const VertexStar t_corner{
      Vector3d::Zero(), {{1, 0, 0}, {-1, 0, 0}, {0, -1, 0}}, Vector3d(0, 0, 1)};
  EXPECT_THROW(vertex_frame(t_corner, kClassic), InputError);
  // Clockwise around the prescribed normal (a flipped normal: not spread).
  const VertexStar clockwise{
      Vector3d::Zero(), {{1, 0, 0}, {0, -1, 0}, {-1, 0, 0}, {0, 1, 0}}, Vector3d(0, 0, 1)};
  EXPECT_THROW(vertex_frame(clockwise, kClassic), InputError);
  const VertexStar zero_normal{
      Vector3d::Zero(), {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}}, Vector3d::Zero()};
  EXPECT_THROW(vertex_frame(zero_normal, kClassic), InputError);
}

}  // namespace
}  // namespace meshspline::coons
