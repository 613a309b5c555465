#include "coons/vertex_jets.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "coons/g2_vertex_condition.hpp"
#include "coons/sphere_star.hpp"
#include "coons/torus_grid.hpp"
#include "meshspline/error.hpp"

namespace meshspline::coons {
namespace {

using Eigen::Vector3d;

// Eq. 11-12 then Sec. 3.6 on torus grid stars, against the exact normal components
// X_uu . n, X_uv . n, X_vv . n of the edge curves and sector patches (scaled by h^2), under
// refinement. Tangential parts are not estimated by Eq. 11 and are not compared.
TEST(VertexJets, SecondDerivativesConvergeOnATorus) {
  for (const TangentMethod method : {TangentMethod::classic, TangentMethod::revolution}) {
    const TangentOptions options{method, 0.5};
    double previous = 0.0;
    for (int level = 0; level < 3; ++level) {
      const testing::TorusGrid torus{2.0, 1.0, 0.2 / (1 << level)};
      const double u = 0.3, v = 0.7;
      const VertexStar star = torus.star(u, v);
      const VertexFrame frame = vertex_frame(star, options);
      const VertexJets jets =
          adjust_to_g2(estimate_vertex_jets(star, frame, torus.sector_tangents(u, v, options)));
      const Vector3d n = torus.normal(u, v);
      double error = 0.0;
      for (int i = 0; i < 4; ++i) {
        const int j = (i + 1) % 4;
        error = std::max(error, std::abs(jets.second_derivatives[i].dot(jets.normal) -
                                         torus.second_derivative(u, v, i, i).dot(n)));
        error = std::max(error, std::abs(jets.twists[i].dot(jets.normal) -
                                         torus.second_derivative(u, v, i, j).dot(n)));
      }
      error /= torus.h * torus.h;
      std::printf("%s h=%.4f max normal-component error / h^2 %.3e\n",
                  method == TangentMethod::classic ? "classic" : "revolution", torus.h, error);
      if (level > 0) {
        EXPECT_GT(std::log2(previous / error), 0.9);
      }
      previous = error;
    }
    EXPECT_LT(previous, 0.05);
  }
}

// On irregular sphere stars of valence 3..8, with the exact normal prescribed, the adjusted
// jets converge to the sphere's second fundamental form -I: C^_ii = -|V_i|^2,
// C^_ij = -V_i . V_j. (With the Sec. 4 normal formula the normal is only O(h) accurate on such
// stars, which is O(1) relative in Eq. 11; those figures are printed for the record.)
double relative_form_error(const testing::SphereStar& sphere, bool prescribe_normal) {
  VertexStar star = sphere.star();
  if (prescribe_normal) star.prescribed_normal = sphere.centre_point;
  const VertexFrame frame = vertex_frame(star, {TangentMethod::classic, 0.5});
  const VertexJets jets = adjust_to_g2(estimate_vertex_jets(star, frame, sphere.sector_tangents()));
  double error = 0.0;
  const int n = sphere.valence;
  for (int i = 0; i < n; ++i) {
    const Vector3d& vi = jets.tangents[i];
    const Vector3d& vj = jets.tangents[(i + 1) % n];
    error = std::max(error, std::abs(jets.second_derivatives[i].dot(jets.normal) + vi.dot(vi)) /
                                vi.squaredNorm());
    error = std::max(
        error, std::abs(jets.twists[i].dot(jets.normal) + vi.dot(vj)) / (vi.norm() * vj.norm()));
  }
  return error;
}

TEST(VertexJets, SecondFundamentalFormConvergesOnASphere) {
  for (int valence = 3; valence <= 8; ++valence) {
    double previous = 0.0;
    for (int level = 0; level < 3; ++level) {
      const testing::SphereStar sphere{valence, 0.2 / (1 << level)};
      const double error = relative_form_error(sphere, true);
      std::printf(
          "valence %d h=%.4f max relative normal-component error %.3e "
          "(estimated normal: %.3e)\n",
          valence, sphere.h, error, relative_form_error(sphere, false));
      if (level > 0) {
        EXPECT_GT(std::log2(previous / error), 0.9);
      }
      previous = error;
    }
    EXPECT_LT(previous, 0.05);
  }
}

TEST(VertexJets, SizeMismatchIsAnInputError) {
  const testing::SphereStar sphere{5, 0.1};
  const VertexStar star = sphere.star();
  const VertexFrame frame = vertex_frame(star, {});
  std::vector<SectorNeighbourTangents> sectors = sphere.sector_tangents();
  sectors.pop_back();
  EXPECT_THROW(estimate_vertex_jets(star, frame, sectors), InputError);
}

}  // namespace
}  // namespace meshspline::coons
