// The shape measures (meshspline/shape.hpp) against closed forms: a bump and a spike of known
// height on a flat grid, a sphere over a cube's faces, an n-gon's sub-quad.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/reference_quad.hpp"
#include "analysis/shape_patches.hpp"
#include "meshspline/differential_geometry.hpp"
#include "meshspline/shape.hpp"
#include "render/interpolated_patch.hpp"

namespace meshspline {
namespace {

using Eigen::Vector3d;

// An odd grid samples the middle (1/2, 1/2) of every patch, where the raised patches peak.
const CurvatureSampling kOddGrid{15, 8};

TEST(Shape, BumpOnAFlatGridStraysItsHeightOverTheFaceDiagonal) {
  const double height = 0.3;
  const PatchSet set = testing::raised_grid(2, 4 * height);
  ASSERT_DOUBLE_EQ(testing::raised_height(2, 4 * height), height);
  const PolygonSoup mesh = testing::flat_grid_mesh();
  const ShapeReport r = measure_shape(set, &mesh, nullptr, kOddGrid);
  ASSERT_EQ(r.dev.size(), 9u);
  EXPECT_NEAR(r.dev_max, height / std::sqrt(2.0), 1e-14);
  EXPECT_EQ(r.dev_worst.value, 4);
  for (int p = 0; p < 9; ++p) {
    if (p != 4) {
      EXPECT_LT(r.dev[p], 1e-15) << "patch " << p;
    }
  }
  // The mesh's diagonal is that of its 3 x 3 square; the bump's top is the farthest point.
  ASSERT_TRUE(r.hausdorff_rel);
  EXPECT_NEAR(*r.hausdorff_rel, height / (3 * std::sqrt(2.0)), 1e-14);
  // z = 16 H u(1 - u) v(1 - v) on the unit square: at the top k1 = k2 = -8 H, so kh = 8 H sqrt 2
  // there, and the flat patches' samples are all 0.
  EXPECT_EQ(r.kh_worst.value, 4);
  EXPECT_EQ(r.kh.p50, 0);
  EXPECT_GE(r.kh.max, 8 * height * std::sqrt(2.0) * (1 - 1e-12));
  EXPECT_FALSE(shape_warning(r));
  ASSERT_TRUE(r.self_intersections);  // a held set; its sides matched geometrically
  EXPECT_TRUE(r.self_intersections->pairs.empty());
  EXPECT_FALSE(r.kh_p99_vs_subdivision);
}

TEST(Shape, SpikeIsFlaggedWithItsPatch) {
  const double lift = 40;
  const PatchSet set = testing::raised_grid(6, lift);
  const PolygonSoup mesh = testing::flat_grid_mesh();
  const ShapeReport r = measure_shape(set, &mesh, nullptr, kOddGrid);
  const double height = testing::raised_height(6, lift);
  EXPECT_NEAR(r.dev_max, height / std::sqrt(2.0), 1e-13);
  EXPECT_EQ(r.dev_worst.value, 4);
  // At the tip z_xx = z_yy = lift B''(1/2) B(1/2) with B = B_3^6, B(1/2) = 20/64 and
  // B''(1/2) = -7.5, and the gradient vanishes: |k| = 7.5 (20/64) lift, times h = sqrt 2, a
  // sample of the odd grid (|k| peaks a little off the tip).
  EXPECT_GE(r.kh.max, 7.5 * 20 / 64 * lift * std::sqrt(2.0) * (1 - 1e-12));
  EXPECT_EQ(r.kh_worst.value, 4);
  EXPECT_GT(r.kh.p99, kShapeKhP99Limit);
  const std::optional<std::string> warning = shape_warning(r);
  ASSERT_TRUE(warning);
  EXPECT_NE(warning->find("patch 4 strays"), std::string::npos) << *warning;
  EXPECT_NE(warning->find("p99 of kh"), std::string::npos) << *warning;
}

// The sphere of radius r over the 6 faces of its inscribed cube, each face's radial projection
// interpolated by a degree-5 spline with 16 x 16 spans (as in the render tests).
struct SphereSet {
  PatchSet patches;
  PolygonSoup mesh;  // the cube
};

SphereSet sphere(double r) {
  SphereSet s;
  for (int k = 0; k < 8; ++k)
    s.mesh.positions.push_back(r * Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1) /
                               std::sqrt(3.0));
  const auto vertex = [&](const Vector3d& direction) {
    for (std::size_t k = 0; k < 8; ++k) {
      if ((s.mesh.positions[k] - r * direction.normalized()).norm() < 1e-12) return VertexId(k);
    }
    return VertexId();
  };
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      const Vector3d e = sign * Vector3d::Unit(axis);
      const Vector3d a = Vector3d::Unit((axis + 1) % 3);
      const Vector3d b = sign * Vector3d::Unit((axis + 2) % 3);
      const auto on_sphere = [&](double u, double v) -> Vector3d {
        return r * (e + u * a + v * b).normalized();
      };
      Patch patch{render::interpolated_patch(on_sphere, 5, 16, -1, 1, -1, 1),
                  FaceId(s.patches.patches.size()),
                  {vertex(e - a - b), vertex(e + a - b), vertex(e + a + b), vertex(e - a + b)},
                  {},
                  {}};
      s.mesh.faces.push_back({patch.corners.begin(), patch.corners.end()});
      s.patches.patches.push_back(patch);
    }
  }
  return s;
}

TEST(Shape, SphereHasTheFaceAngularSizeAsKh) {
  const double r = 2;
  const SphereSet s = sphere(r);
  // h: opposite corners of a face, at angle acos(-1/3) on the sphere: chord r sqrt(8/3).
  const double h = r * std::sqrt(8.0 / 3);
  const std::vector<double> sizes = patch_face_sizes(PatchSetSource(s.patches), &s.mesh);
  for (const double size : sizes) EXPECT_NEAR(size, h, 1e-14);
  const CurvatureSamples samples = patch_curvature_samples(s.patches, sizes, kOddGrid);
  ASSERT_EQ(samples.kh.size(), 6u * 15 * 15);
  EXPECT_EQ(samples.singular, 0);
  // |k_i| = 1/r up to the interpolation error (< 1e-3 / r, tests/render/test_curvature_map.cpp).
  for (const double kh : samples.kh) EXPECT_NEAR(kh, h / r, 1e-3 * h / r);
  // The thin-plate energy of a sphere: 2 / r^2 times its area 4 pi r^2.
  EXPECT_NEAR(samples.thin_plate_energy, 8 * M_PI, 1e-3);
  EXPECT_NEAR(samples.area, 4 * M_PI * r * r, 1e-6);

  const ShapeReport report = measure_shape(s.patches, &s.mesh, nullptr, kOddGrid);
  EXPECT_NEAR(report.kh.max, h / r, 1e-3 * h / r);
  EXPECT_NEAR(report.thin_plate_energy, samples.thin_plate_energy, 1e-12);
  // Farthest from its flat face is the face's middle, r - r / sqrt 3 above it; D = 2 r; the
  // cube's face middles are as far from the sphere.
  EXPECT_NEAR(report.dev_max, (r - r / std::sqrt(3.0)) / h, 1e-6);
  ASSERT_TRUE(report.hausdorff_rel);
  EXPECT_NEAR(*report.hausdorff_rel, (1 - 1 / std::sqrt(3.0)) / 2, 1e-6);

  // Against itself as the reference, both ratios are 1.
  const ShapeReport against = measure_shape(s.patches, &s.mesh, &samples, kOddGrid);
  EXPECT_DOUBLE_EQ(*against.kh_p99_vs_subdivision, 1);
  EXPECT_DOUBLE_EQ(*against.energy_vs_subdivision, 1);
}

TEST(Shape, NgonSubQuadIsCornerEdgeMiddlesAndCentroid) {
  PolygonSoup mesh;
  for (int k = 0; k < 5; ++k)
    mesh.positions.emplace_back(std::cos(2 * M_PI * k / 5), std::sin(2 * M_PI * k / 5), 0.1 * k);
  mesh.faces.push_back({VertexId(0), VertexId(1), VertexId(2), VertexId(3), VertexId(4)});
  Patch patch;
  patch.face = FaceId(0);
  patch.corners = {VertexId(), VertexId(2), VertexId(), VertexId()};
  const std::array<Vector3d, 4> far{Vector3d(9, 9, 9), Vector3d(9, 9, 9), Vector3d(9, 9, 9),
                                    Vector3d(9, 9, 9)};
  const analysis::BilinearQuad quad = analysis::reference_quad(patch, far, &mesh);
  Vector3d centroid = Vector3d::Zero();
  for (const Vector3d& p : mesh.positions) centroid += p / 5;
  const auto& v = mesh.positions;
  EXPECT_EQ(quad.corners[0], v[2]);
  EXPECT_EQ(quad.corners[1], 0.5 * (v[2] + v[3]));
  EXPECT_TRUE(quad.corners[2].isApprox(centroid, 1e-15));
  EXPECT_EQ(quad.corners[3], 0.5 * (v[1] + v[2]));
  // The distance of a point above the sub-quad's middle is its height over that (flat) quad
  // where the quad is planar; here it is not, so compare with a dense sampling of the quad.
  const Vector3d p(0.2, 0.3, 1.0);
  double nearest = 1e300;
  for (int i = 0; i <= 400; ++i) {
    for (int j = 0; j <= 400; ++j) {
      const double s = i / 400.0, t = j / 400.0;
      const Vector3d q = (1 - s) * (1 - t) * quad.corners[0] + s * (1 - t) * quad.corners[1] +
                         s * t * quad.corners[2] + (1 - s) * t * quad.corners[3];
      nearest = std::min(nearest, (q - p).norm());
    }
  }
  const double d = analysis::distance_to(quad, p);
  EXPECT_LE(d, nearest + 1e-12);
  EXPECT_GT(d, nearest - 1e-4);
}

}  // namespace
}  // namespace meshspline
