// The fair choice of the Sec. 6.6 tangential unknowns (second_cross_fairing.hpp) on
// catmark_lefthanded, whose long thin bevel quads pinch with the paper's least change: many
// patches get fairer, the pinch of a thin one flattens, and the patches still meet their corner
// data; and the energy against closed forms.
#include "coons/second_cross_fairing.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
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

// The largest |principal curvature| on a 21 x 21 grid of the patch.
double largest_curvature(const BSplineSurface& s) {
  double largest = 0;
  for (int a = 0; a <= 20; ++a) {
    for (int b = 0; b <= 20; ++b) {
      const SurfacePartials d = s.derivatives(a / 20.0, b / 20.0, 2, 2);
      const Eigen::Vector3d n = d(1, 0).cross(d(0, 1)).normalized();
      Eigen::Matrix2d first, second;
      first << d(1, 0).dot(d(1, 0)), d(1, 0).dot(d(0, 1)), d(1, 0).dot(d(0, 1)),
          d(0, 1).dot(d(0, 1));
      second << d(2, 0).dot(n), d(1, 1).dot(n), d(1, 1).dot(n), d(0, 2).dot(n);
      const Eigen::Vector2cd k = (first.inverse() * second).eigenvalues();
      largest = std::max({largest, std::abs(k[0]), std::abs(k[1])});
    }
  }
  return largest;
}

// Face 374 is a rectangle of 0.0875 by 0.0072 on a bevel (curvature about 110 across it), on
// which the least change pinches the patch (|k| over 2000 inside).
TEST(SecondCrossFairing, ThinQuadsOfCatmarkLefthandedGetFairer) {
  const PolyMesh mesh(
      read_polygon_soup(std::string(MESHSPLINE_TEST_DATA) + "/corpus/real/catmark_lefthanded.obj"));
  const QuadMesh quads = quadrangulate(mesh);
  ASSERT_EQ(quads.mesh.num_faces(), mesh.num_faces());
  CoonsOptions fair_options;
  fair_options.fair_second_cross = true;
  const CoonsEdgeData edges = coons_edge_data(quads);
  const CoonsEdgeData fair_edges = coons_edge_data(quads, fair_options);
  int fairer = 0;
  double worst_mismatch = 0;
  for (std::size_t f = 0; f < quads.mesh.num_faces(); ++f) {
    const FaceEnds ends = face_ends(quads.mesh, edges, FaceId(f));
    const G2Patch fair = g2_face_patch(fairest_face_ends(ends));
    if (energy(fair.surface) < energy(g2_face_patch(ends).surface)) ++fairer;
    // the edges stage writes each face's choice into the ends it shares with its neighbours
    const G2Patch stage = g2_face_patch(face_ends(quads.mesh, fair_edges, FaceId(f)));
    EXPECT_EQ(stage.surface.control_points(), fair.surface.control_points()) << "face " << f;
    for (const double m : fair.corner_mismatch) worst_mismatch = std::max(worst_mismatch, m);
  }
  EXPECT_GT(fairer, 100);
  // The mesh spans about 2.5: the corner partials still agree to rounding.
  EXPECT_LT(worst_mismatch, 1e-9);
  const FaceEnds thin = face_ends(quads.mesh, edges, FaceId(374));
  const double least = largest_curvature(g2_face_patch(thin).surface);
  const double fair = largest_curvature(g2_face_patch(fairest_face_ends(thin)).surface);
  EXPECT_GT(least, 2000);
  EXPECT_LT(fair, 0.5 * least) << least << " -> " << fair;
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
