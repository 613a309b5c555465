#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "meshspline/error.hpp"
#include "meshspline/mesh_soup.hpp"
#include "meshspline/subdivision_curvature_samples.hpp"
#include "subdivision_test_meshes.hpp"

namespace meshspline {
namespace {

TEST(SubdivisionCurvatureSamples, FlatGridHasNoCurvatureAndTheGridsArea) {
  const PolyMesh grid = test::height_grid(5, [](int, int) { return 0.0; });
  const CurvatureSampling sampling{4, 8};
  const CurvatureSamples samples = subdivision_curvature_samples(grid, sampling);
  EXPECT_EQ(samples.kh.size(), 16u * 4 * 4);
  EXPECT_EQ(samples.singular, 0);
  for (double kh : samples.kh) EXPECT_EQ(kh, 0.0);
  EXPECT_EQ(samples.thin_plate_energy, 0.0);
  // Boundary edges and corners interpolated, the limit of a uniform flat grid is its square.
  EXPECT_NEAR(samples.area, 16.0, 1e-12);
}

TEST(SubdivisionCurvatureSamples, NGonsAreSampledPerSubFace) {
  const PolyMesh prism = test::prism(5);
  const CurvatureSamples samples = subdivision_curvature_samples(prism, {3, 6});
  EXPECT_EQ(samples.kh.size(), (5u + 2 * 5) * 3 * 3);
  EXPECT_EQ(samples.singular, 0);
  for (double kh : samples.kh) EXPECT_GT(kh, 0.0);
  EXPECT_GT(samples.thin_plate_energy, 0.0);
  EXPECT_TRUE(std::isfinite(samples.thin_plate_energy));
}

TEST(SubdivisionCurvatureSamples, AreFreeOfScale) {
  const PolyMesh cube = test::make_mesh(test::cube_positions(), test::cube_faces());
  std::vector<Eigen::Vector3d> scaled = test::cube_positions();
  for (Eigen::Vector3d& p : scaled) p *= 7;
  const PolyMesh big = test::make_mesh(scaled, test::cube_faces());
  const CurvatureSamples a = subdivision_curvature_samples(cube, {5, 8});
  const CurvatureSamples b = subdivision_curvature_samples(big, {5, 8});
  ASSERT_EQ(a.kh.size(), b.kh.size());
  for (std::size_t i = 0; i < a.kh.size(); ++i) EXPECT_NEAR(a.kh[i], b.kh[i], 1e-12 * a.kh[i]);
  EXPECT_NEAR(a.thin_plate_energy, b.thin_plate_energy, 1e-12 * a.thin_plate_energy);
  EXPECT_NEAR(b.area, 49 * a.area, 1e-12 * b.area);
}

// A sphere's thin-plate energy is 8 pi whatever its radius; the limit of a fine cube sphere
// (8 x 8 quads a side, projected on the unit sphere) is close to a sphere.
TEST(SubdivisionCurvatureSamples, CubeSphereEnergyIsNearlyTheSpheres) {
  const PolyMesh mesh(read_polygon_soup(std::filesystem::path(MESHSPLINE_TEST_DATA) / "corpus" /
                                        "generated" / "cubesphere_8.obj"));
  const CurvatureSamples samples = subdivision_curvature_samples(mesh);
  EXPECT_NEAR(samples.thin_plate_energy, 8 * std::numbers::pi, 0.01 * 8 * std::numbers::pi);
  EXPECT_EQ(samples.singular, 0);
}

TEST(SubdivisionCurvatureSamples, RefusesAnEmptyGrid) {
  const PolyMesh cube = test::make_mesh(test::cube_positions(), test::cube_faces());
  EXPECT_THROW(subdivision_curvature_samples(cube, {0, 8}), InputError);
  EXPECT_THROW(subdivision_curvature_samples(cube, {4, 0}), InputError);
}

}  // namespace
}  // namespace meshspline
