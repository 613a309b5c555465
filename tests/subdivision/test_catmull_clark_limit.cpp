#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "meshspline/catmull_clark_limit.hpp"
#include "meshspline/error.hpp"
#include "meshspline/mesh.hpp"
#include "subdivision_test_meshes.hpp"

namespace meshspline {
namespace {

using test::make_mesh;

// Limit point of an interior vertex of valence n in a quad mesh: (n^2 v + 4 sum e_j + sum f_j)
// / (n (n + 5)), e_j the edge neighbours, f_j the diagonal corners of the faces (Halstead,
// Kass and DeRose 1993, "Efficient, fair interpolation using Catmull-Clark surfaces", App. A).
Eigen::Vector3d limit_mask(const PolyMesh& mesh, VertexId v) {
  const double n = static_cast<double>(mesh.valence(v));
  Eigen::Vector3d sum = n * n * mesh.position(v);
  for (HalfedgeId h : mesh.outgoing(v)) {
    sum += 4 * mesh.position(mesh.head(h)) + mesh.position(mesh.head(mesh.next(h)));
  }
  return sum / (n * (n + 5));
}

// Limit point of a smooth boundary vertex: the cubic B-spline mask (1, 4, 1) / 6 along the
// boundary.
Eigen::Vector3d boundary_mask(const PolyMesh& mesh, VertexId v) {
  const HalfedgeId out = mesh.halfedge(v);
  return (mesh.position(mesh.head(out)) + 4 * mesh.position(v) +
          mesh.position(mesh.tail(mesh.prev(out)))) /
         6;
}

TEST(CatmullClarkLimit, CubeVerticesGoToTheValenceThreeLimitPoint) {
  const PolyMesh cube = make_mesh(test::cube_positions(), test::cube_faces());
  const CatmullClarkLimit limit(cube);
  for (std::size_t v = 0; v < cube.num_vertices(); ++v) {
    const Eigen::Vector3d expected = limit_mask(cube, VertexId(v));
    // On [-1, 1]^3 the edge neighbours of v sum to v, the diagonal corners to -v: (9 v + 4 v -
    // v) / 24 = v / 2.
    EXPECT_LT((expected - 0.5 * cube.position(VertexId(v))).norm(), 1e-15);
    EXPECT_LT((limit.vertex_position(VertexId(v)) - expected).norm(), 1e-12) << "vertex " << v;
    const std::optional<Eigen::Vector3d> normal = limit.vertex_normal(VertexId(v));
    ASSERT_TRUE(normal);
    // Rounding of the eight refinement levels Bfr takes the corner tangents from.
    EXPECT_LT((*normal - cube.position(VertexId(v)).normalized()).norm(), 1e-11) << "vertex " << v;
  }
}

TEST(CatmullClarkLimit, RegularGridVertexIsTheOneThirtySixthStencil) {
  const PolyMesh grid =
      test::height_grid(6, [](int i, int j) { return std::sin(1.3 * i + 0.7 * j); });
  const CatmullClarkLimit limit(grid);
  int interior = 0;
  for (std::size_t v = 0; v < grid.num_vertices(); ++v) {
    if (grid.is_boundary(VertexId(v))) continue;
    ASSERT_EQ(grid.valence(VertexId(v)), 4u);
    EXPECT_LT((limit.vertex_position(VertexId(v)) - limit_mask(grid, VertexId(v))).norm(), 1e-12)
        << "vertex " << v;
    ++interior;
  }
  EXPECT_EQ(interior, 16);
}

TEST(CatmullClarkLimit, BoundaryVerticesFollowTheBoundaryCurve) {
  const PolyMesh grid = test::height_grid(4, [](int i, int j) { return 0.1 * i * j; });
  const CatmullClarkLimit corners_kept(grid);
  const CatmullClarkLimit corners_rounded(grid, {SubdivisionBoundary::kEdgeOnly});
  int corners = 0;
  for (std::size_t i = 0; i < grid.num_vertices(); ++i) {
    const VertexId v(i);
    if (!grid.is_boundary(v)) continue;
    const Eigen::Vector3d curve = boundary_mask(grid, v);
    EXPECT_LT((corners_rounded.vertex_position(v) - curve).norm(), 1e-12) << "vertex " << i;
    if (grid.valence(v) == 2) {
      EXPECT_LT((corners_kept.vertex_position(v) - grid.position(v)).norm(), 1e-12);
      EXPECT_GT((curve - grid.position(v)).norm(), 0.1);
      ++corners;
    } else {
      EXPECT_LT((corners_kept.vertex_position(v) - curve).norm(), 1e-12) << "vertex " << i;
    }
  }
  EXPECT_EQ(corners, 4);
}

TEST(CatmullClarkLimit, FlatGridLimitIsPlanar) {
  const PolyMesh grid = test::height_grid(5, [](int, int) { return 0.0; });
  const CatmullClarkLimit limit(grid);
  for (std::size_t f = 0; f < limit.num_faces(); ++f) {
    for (double s : {0.0, 0.3, 1.0}) {
      for (double t : {0.0, 0.6, 1.0}) {
        const SurfaceJet jet = limit.evaluate(FaceId(f), 0, s, t);
        for (const Eigen::Vector3d& d : {jet.point, jet.su, jet.sv, jet.suu, jet.suv, jet.svv}) {
          EXPECT_EQ(d.z(), 0.0);
        }
        EXPECT_GT(jet.su.cross(jet.sv).z(), 0);  // counter-clockwise faces: normal +z
      }
    }
  }
}

// Central differences of the positions and first partials, at points inside (sub-)faces (as
// close to an extraordinary corner as the default samples), away from the dyadic lines where
// Bfr's pieces of an irregular face meet (only C1 there).
void expect_derivatives_match_differences(const CatmullClarkLimit& limit, FaceId f, int sub) {
  const double d = 1e-5;
  for (double s : {0.03, 0.3, 0.6, 0.97}) {
    for (double t : {0.03, 0.4, 0.97}) {
      const SurfaceJet jet = limit.evaluate(f, sub, s, t);
      const SurfaceJet sp = limit.evaluate(f, sub, s + d, t);
      const SurfaceJet sm = limit.evaluate(f, sub, s - d, t);
      const SurfaceJet tp = limit.evaluate(f, sub, s, t + d);
      const SurfaceJet tm = limit.evaluate(f, sub, s, t - d);
      const double scale = jet.su.norm() + jet.sv.norm();
      EXPECT_LT(((sp.point - sm.point) / (2 * d) - jet.su).norm(), 1e-7 * scale);
      EXPECT_LT(((tp.point - tm.point) / (2 * d) - jet.sv).norm(), 1e-7 * scale);
      EXPECT_LT(((sp.su - sm.su) / (2 * d) - jet.suu).norm(), 1e-6 * scale);
      EXPECT_LT(((tp.su - tm.su) / (2 * d) - jet.suv).norm(), 1e-6 * scale);
      EXPECT_LT(((sp.sv - sm.sv) / (2 * d) - jet.suv).norm(), 1e-6 * scale);
      EXPECT_LT(((tp.sv - tm.sv) / (2 * d) - jet.svv).norm(), 1e-6 * scale);
    }
  }
}

TEST(CatmullClarkLimit, DerivativesMatchFiniteDifferencesOnQuadsAndNGons) {
  const PolyMesh prism = test::prism(5);
  const CatmullClarkLimit limit(prism);
  for (std::size_t f = 0; f < prism.num_faces(); ++f) {
    const int subs = limit.num_sub_faces(FaceId(f));
    EXPECT_EQ(subs, prism.degree(FaceId(f)) == 4 ? 1 : 5);
    for (int sub = 0; sub < subs; ++sub) {
      SCOPED_TRACE("face " + std::to_string(f) + " sub-face " + std::to_string(sub));
      expect_derivatives_match_differences(limit, FaceId(f), sub);
    }
  }
}

TEST(CatmullClarkLimit, SubFacesMeetAsDocumented) {
  const PolyMesh prism = test::prism(3);  // two triangles, three quads
  const CatmullClarkLimit limit(prism);
  for (std::size_t f = 0; f < prism.num_faces(); ++f) {
    const FaceId face(f);
    const std::vector<HalfedgeId> corners = prism.face_halfedges(face);
    const int n = static_cast<int>(corners.size());
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector3d corner = limit.vertex_position(prism.tail(corners[k]));
      EXPECT_LT((limit.corner_jet(face, k).point - corner).norm(), 1e-12);
      if (n == 4) continue;
      EXPECT_LT((limit.evaluate(face, k, 0, 0).point - corner).norm(), 1e-12);
      // Sub-face k's side from the midpoint of edge k to the centre is sub-face k + 1's side
      // from that midpoint to the centre.
      for (double t : {0.0, 0.4, 1.0}) {
        EXPECT_LT(
            (limit.evaluate(face, k, 1, t).point - limit.evaluate(face, (k + 1) % n, t, 1).point)
                .norm(),
            1e-12);
      }
    }
  }
  const std::vector<HalfedgeId> quad = prism.face_halfedges(FaceId(2));
  ASSERT_EQ(quad.size(), 4u);
  const double corner_uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int k = 0; k < 4; ++k) {
    EXPECT_LT((limit.evaluate(FaceId(2), 0, corner_uv[k][0], corner_uv[k][1]).point -
               limit.vertex_position(prism.tail(quad[k])))
                  .norm(),
              1e-12);
  }
}

TEST(CatmullClarkLimit, CopiesEvaluateLikeTheOriginal) {
  const PolyMesh cube = make_mesh(test::cube_positions(), test::cube_faces());
  std::optional<CatmullClarkLimit> original(std::in_place, cube);
  const CatmullClarkLimit copy = *original;
  const Eigen::Vector3d point = original->evaluate(FaceId(1), 0, 0.3, 0.4).point;
  original.reset();
  EXPECT_EQ(copy.evaluate(FaceId(1), 0, 0.3, 0.4).point, point);
}

TEST(CatmullClarkLimit, RefusesARefinementLevelOutOfRange) {
  const PolyMesh cube = make_mesh(test::cube_positions(), test::cube_faces());
  EXPECT_THROW(CatmullClarkLimit(cube, {SubdivisionBoundary::kEdgeAndCorner, 0}), InputError);
  EXPECT_THROW(CatmullClarkLimit(cube, {SubdivisionBoundary::kEdgeAndCorner, 11}), InputError);
}

}  // namespace
}  // namespace meshspline
