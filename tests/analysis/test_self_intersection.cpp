// Self-intersections of patch sets: crossings and folds that must be found, and sets whose
// patches only touch along shared sides and corners, where none may be reported.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <random>

#include "analysis/tessellation_grid.hpp"
#include "analysis/test_patches.hpp"
#include "meshspline/coons.hpp"
#include "meshspline/error.hpp"
#include "meshspline/self_intersection.hpp"
#include "support/corpus.hpp"

namespace meshspline {
namespace {

using Vec = Eigen::Vector3d;

PatchSet set_of(std::vector<BSplineSurface> surfaces) {
  PatchSet set;
  for (const BSplineSurface& s : surfaces) set.patches.push_back(testing::patch_of(s));
  return set;
}

BSplineSurface quad(const Vec& p00, const Vec& p10, const Vec& p01, const Vec& p11) {
  return testing::bezier_patch({{p00, p01}, {p10, p11}});
}

TEST(TessellationGrid, TrianglesStayWithinTheTolerance) {
  // A wavy bicubic refined into 3 x 2 knot spans, and random points of every triangle.
  const BSplineSurface wavy = testing::bezier_patch(testing::random_bicubic(7));
  const double tolerance = 1e-3;
  const analysis::TessellationGrid grid = analysis::tessellation_grid(wavy, tolerance, 1000);
  ASSERT_FALSE(grid.capped);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  double worst = 0;
  for (std::size_t i = 0; i + 1 < grid.u.size(); ++i) {
    for (std::size_t j = 0; j + 1 < grid.v.size(); ++j) {
      for (int k = 0; k < 20; ++k) {
        double a = unit(rng), b = unit(rng);
        if (a + b > 1) a = 1 - a, b = 1 - b;
        // Lower triangle (i, j), (i + 1, j), (i + 1, j + 1): u weight a + b, v weight b.
        const double u = grid.u[i] + (a + b) * (grid.u[i + 1] - grid.u[i]);
        const double v = grid.v[j] + b * (grid.v[j + 1] - grid.v[j]);
        const Vec linear = (1 - a - b) * grid.point(i, j) + a * grid.point(i + 1, j) +
                           b * grid.point(i + 1, j + 1);
        worst = std::max(worst, (wavy.evaluate(u, v) - linear).norm());
      }
    }
  }
  EXPECT_LE(worst, tolerance);
  EXPECT_GT(worst, tolerance / 50);  // the bound is not wildly pessimistic either
}

TEST(TessellationGrid, FlatPatchIsOneCellAndEveryKnotIsAGridLine) {
  const BSplineSurface flat(
      1, 1, {0, 0, 0.25, 1, 1}, {0, 0, 1, 1}, 3, 2,
      {Vec(0, 0, 0), Vec(0, 1, 0), Vec(0.25, 0, 0), Vec(0.25, 1, 0), Vec(1, 0, 0), Vec(1, 1, 0)});
  const analysis::TessellationGrid grid = analysis::tessellation_grid(flat, 1e-6, 8);
  EXPECT_EQ(grid.u, (std::vector<double>{0, 0.25, 1}));
  EXPECT_EQ(grid.v, (std::vector<double>{0, 1}));
}

TEST(SelfIntersection, TwoCrossingPatchesAreReportedOnTheirCrossingLine) {
  // z = 0 over [0, 1]^2 and the plane x = 0.5 standing through it; no adjacency.
  const PatchSet set =
      set_of({quad(Vec(0, 0, 0), Vec(1, 0, 0), Vec(0, 1, 0), Vec(1, 1, 0)),
              quad(Vec(0.5, 0, -1), Vec(0.5, 0, 1), Vec(0.5, 1, -1), Vec(0.5, 1, 1))});
  const SelfIntersections found = find_self_intersections(set);
  ASSERT_EQ(found.pairs.size(), 1u);
  EXPECT_EQ(found.pairs[0].a.value, 0);
  EXPECT_EQ(found.pairs[0].b.value, 1);
  EXPECT_GT(found.pairs[0].triangle_pairs, 0);
  // Flat patches are tessellated exactly, so the point lies on the line x = 0.5, z = 0.
  EXPECT_NEAR(found.pairs[0].point.x(), 0.5, 1e-12);
  EXPECT_NEAR(found.pairs[0].point.z(), 0, 1e-12);
  EXPECT_TRUE(found.coarse_patches.empty());
}

TEST(SelfIntersection, PatchesApartAreNotReported) {
  const PatchSet set =
      set_of({quad(Vec(0, 0, 0), Vec(1, 0, 0), Vec(0, 1, 0), Vec(1, 1, 0)),
              quad(Vec(0.5, 0, 0.1), Vec(0.5, 0, 1), Vec(0.5, 1, 0.1), Vec(0.5, 1, 1))});
  EXPECT_TRUE(find_self_intersections(set).pairs.empty());
}

// The cubic (0, 0), (3, 2), (-2, 2), (1, 0) in the xz-plane, extruded along y: the loop crosses
// itself where x(t) = x(1 - t), at t = (2 - sqrt 3) / 4, the point x = 0.5, z = 6 t (1 - t) = 3/8.
BSplineSurface looped_patch() {
  const std::vector<Vec> profile{Vec(0, 0, 0), Vec(3, 0, 2), Vec(-2, 0, 2), Vec(1, 0, 0)};
  testing::Net net(4);
  for (int i = 0; i < 4; ++i) net[i] = {profile[i], profile[i] + Vec(0, 1, 0)};
  return testing::bezier_patch(net);
}

TEST(SelfIntersection, PatchFoldedOverItselfIsReportedAtItsLoop) {
  const SelfIntersectionOptions options;
  const SelfIntersections found = find_self_intersections(set_of({looped_patch()}), options);
  ASSERT_EQ(found.pairs.size(), 1u);
  EXPECT_EQ(found.pairs[0].a.value, 0);
  EXPECT_EQ(found.pairs[0].b.value, 0);
  // Both branches of the tessellated loop are within e = tolerance * h (h = sqrt 2, the corner
  // diagonal) of the curve, and cross at about 100 degrees, so their crossing is within
  // e / sin(50 deg) < 2 e of the curve's.
  const double e = options.tolerance * std::sqrt(2.0);
  EXPECT_NEAR(found.pairs[0].point.x(), 0.5, 2 * e);
  EXPECT_NEAR(found.pairs[0].point.z(), 0.375, 2 * e);
}

// A 3 x 3 grid of wavy bicubic patches over [0, 3]^2 cut from one C1 surface, z = 0.4 sin(2x)
// cos(1.5y) sampled on each patch's Bezier net by its values (the shared rows coincide, so
// neighbours meet exactly along their sides), with the adjacency of the grid.
PatchSet wavy_grid() {
  auto height = [](double x, double y) { return 0.4 * std::sin(2 * x) * std::cos(1.5 * y); };
  PatchSet set;
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) {
      testing::Net net(4, std::vector<Vec>(4));
      for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) {
          const double x = a + i / 3.0, y = b + j / 3.0;
          net[i][j] = Vec(x, y, height(x, y));
        }
      }
      set.patches.push_back(testing::patch_of(testing::bezier_patch(net)));
    }
  }
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) {
      if (a + 1 < 3) {
        set.adjacency.push_back(
            testing::meet(3 * a + b, PatchSide::kEast, 3 * (a + 1) + b, PatchSide::kWest));
      }
      if (b + 1 < 3) {
        set.adjacency.push_back(
            testing::meet(3 * a + b, PatchSide::kNorth, 3 * a + b + 1, PatchSide::kSouth));
      }
    }
  }
  return set;
}

TEST(SelfIntersection, NeighboursTouchingAlongSidesAndCornersAreNotReported) {
  const SelfIntersections found = find_self_intersections(wavy_grid());
  EXPECT_TRUE(found.pairs.empty());
  EXPECT_GT(found.triangles, 9 * 2);
}

TEST(SelfIntersection, WithoutAdjacencyTheSidesThatMeetAreMatchedGeometrically) {
  // As read from STEP or IGES: the 12 shared sides are found by match_boundaries.
  PatchSet set = wavy_grid();
  set.adjacency.clear();
  EXPECT_TRUE(find_self_intersections(set).pairs.empty());
}

TEST(SelfIntersection, NeighbourFoldedOntoItsNeighbourIsReported) {
  // The middle patch of the grid lifted and pushed through its east neighbour.
  PatchSet set = wavy_grid();
  testing::Net net = testing::net_of(set.patches[4].surface);
  net[2][1] += Vec(2.5, 0, 0.2);
  net[2][2] += Vec(2.5, 0, -0.2);
  set.patches[4].surface = testing::bezier_patch(net);
  const SelfIntersections found = find_self_intersections(set);
  ASSERT_FALSE(found.pairs.empty());
  bool with_east = false;
  for (const PatchIntersection& p : found.pairs) with_east |= p.a.value == 4 && p.b.value == 7;
  EXPECT_TRUE(with_east);
}

PatchSet coons_of(const std::string& mesh) {
  return test::build_corpus_coons(mesh).patches;
}

TEST(SelfIntersection, ClosedFairG2SurfacesHaveNone) {
  // A sphere of 96 degree-11 patches with valence-3 corners, and one whose poles join many
  // quads at one corner point (quadrangulated triangle fans).
  for (const char* mesh :
       {"generated/cubesphere_4.obj", "extra/uv_sphere_8.obj", "generated/torus_10x8.obj"}) {
    const SelfIntersections found = find_self_intersections(coons_of(mesh));
    EXPECT_TRUE(found.pairs.empty()) << mesh << ": " << found.pairs.size() << " pairs, first "
                                     << found.pairs[0].a.value << " " << found.pairs[0].b.value;
    EXPECT_TRUE(found.coarse_patches.empty()) << mesh;
  }
}

TEST(SelfIntersection, SameForAnyThreadCount) {
  PatchSet set = coons_of("generated/cubesphere_2.obj");
  // Push one patch's interior through the sphere so that there is something to report.
  BSplineSurface& s = set.patches[0].surface;
  std::vector<Vec> points = s.control_points();
  const Vec centre = Vec::Zero();
  for (int i = 8; i < 22; ++i) {
    for (int j = 8; j < 22; ++j) {
      Vec& p = points[static_cast<std::size_t>(i * s.count_v() + j)];
      p = centre - 0.5 * (p - centre);
    }
  }
  s = BSplineSurface(s.degree_u(), s.degree_v(), s.knots_u(), s.knots_v(), s.count_u(), s.count_v(),
                     points);
  SelfIntersections one, many;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = find_self_intersections(set);
  }
  many = find_self_intersections(set);
  ASSERT_FALSE(one.pairs.empty());
  ASSERT_EQ(one.pairs.size(), many.pairs.size());
  for (std::size_t k = 0; k < one.pairs.size(); ++k) {
    EXPECT_EQ(one.pairs[k].a, many.pairs[k].a);
    EXPECT_EQ(one.pairs[k].b, many.pairs[k].b);
    EXPECT_EQ(one.pairs[k].point, many.pairs[k].point);
    EXPECT_EQ(one.pairs[k].triangle_pairs, many.pairs[k].triangle_pairs);
  }
}

TEST(SelfIntersection, RefusesBadOptions) {
  const PatchSet set = set_of({looped_patch()});
  EXPECT_THROW(find_self_intersections(set, {0.0, 32}), InputError);
  EXPECT_THROW(find_self_intersections(set, {NAN, 32}), InputError);
  EXPECT_THROW(find_self_intersections(set, {1e-2, 0}), InputError);
}

}  // namespace
}  // namespace meshspline
