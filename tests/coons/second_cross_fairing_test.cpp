// The fair choice of the Sec. 6.6 tangential unknowns (second_cross_fairing.hpp) on
// catmark_lefthanded, whose long thin bevel quads pinch with the paper's least change: no patch
// gets a higher thin-plate energy, the total falls, and the patches still meet their corner data.
#include "coons/second_cross_fairing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "coons/coons_build.hpp"
#include "coons/quadrangulation.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/mesh_soup.hpp"

namespace meshspline::coons {
namespace {

double energy(const BSplineSurface& patch) {
  return frozen_thin_plate_energy(patch, patch);
}

TEST(SecondCrossFairing, ThinQuadsOfCatmarkLefthandedGetFairer) {
  const PolyMesh mesh(
      read_polygon_soup(std::string(MESHSPLINE_TEST_DATA) + "/corpus/real/catmark_lefthanded.obj"));
  const QuadMesh quads = quadrangulate(mesh);
  const CoonsEdgeData edges = coons_edge_data(quads);
  double least_total = 0, fair_total = 0, worst_mismatch = 0;
  int fairer = 0;
  for (std::size_t f = 0; f < quads.mesh.num_faces(); ++f) {
    const FaceEnds ends = face_ends(quads.mesh, edges, FaceId(f));
    const G2Patch least = g2_face_patch(ends);
    const G2Patch fair = fairest_g2_patch(ends);
    const double before = energy(least.surface), after = energy(fair.surface);
    EXPECT_LE(after, before) << "face " << f;
    if (after < before) ++fairer;
    least_total += before;
    fair_total += after;
    for (const double m : fair.corner_mismatch) worst_mismatch = std::max(worst_mismatch, m);
  }
  EXPECT_GT(fairer, 100);
  EXPECT_LT(fair_total, least_total) << least_total << " -> " << fair_total;
  // The mesh spans about 2.5: the corner partials agree to rounding.
  EXPECT_LT(worst_mismatch, 1e-9);
}

// S(u, v) = (u, v, u^2) in the G2 patch space (control points from the blossoms of t and t^2):
// S_uu = (0, 0, 2) and G = diag(1 + 4 u^2, 1), so the energy is the integral over [0, 1] of
// 4 (1 + 4 u^2)^(-3/2), 4 / sqrt(5); a plane has none.
TEST(SecondCrossFairing, EnergyOfAParabolicCylinderAndOfAPlane) {
  const std::vector<double>& t = g2_patch_knots();
  const int p = kG2PatchDegree;
  std::vector<double> linear(kG2PatchCount, 0.0), square(kG2PatchCount, 0.0);
  for (int i = 0; i < kG2PatchCount; ++i) {
    for (int j = 1; j <= p; ++j) {
      linear[i] += t[i + j] / p;
      for (int k = j + 1; k <= p; ++k) square[i] += t[i + j] * t[i + k] / (p * (p - 1) / 2.0);
    }
  }
  std::vector<Eigen::Vector3d> cylinder, plane;
  for (int i = 0; i < kG2PatchCount; ++i) {
    for (int j = 0; j < kG2PatchCount; ++j) {
      cylinder.emplace_back(linear[i], linear[j], square[i]);
      plane.emplace_back(linear[i], linear[j], 0.5 * linear[i] - 0.25 * linear[j]);
    }
  }
  const BSplineSurface s(p, p, t, t, kG2PatchCount, kG2PatchCount, cylinder);
  EXPECT_NEAR(s.evaluate(0.3, 0.6).z(), 0.09, 1e-14);
  EXPECT_NEAR(energy(s), 4 / std::sqrt(5.0), 1e-9);
  EXPECT_LT(energy(BSplineSurface(p, p, t, t, kG2PatchCount, kG2PatchCount, plane)), 1e-20);
}

}  // namespace
}  // namespace meshspline::coons
