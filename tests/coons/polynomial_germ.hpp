#pragma once
// A C-infinity surface around a vertex split into n sector patches, with exact derivatives:
// the rotated graph X(x, y) = O + Q (x, y, f(x, y)) of a quartic f, and per sector a polynomial
// chart sigma_i(s, t) = gamma_i(s) + gamma_{i+1}(t) + (mixed terms) into the (x, y) plane, so the
// patches P_i = X o sigma_i share their edges exactly (P_i(s, 0) = P_{i-1}(0, s)). Every mixed
// partial of P_i at the corner up to total order 4 is computed exactly by truncated bivariate
// polynomial arithmetic.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "coons/vertex_jets.hpp"

namespace meshspline::coons::testing {

// Coefficients c[a][b] of s^a t^b, truncated at total degree 4.
struct Bivariate {
  std::array<std::array<double, 5>, 5> c{};

  Bivariate operator+(const Bivariate& o) const {
    Bivariate r;
    for (int a = 0; a < 5; ++a)
      for (int b = 0; a + b < 5; ++b) r.c[a][b] = c[a][b] + o.c[a][b];
    return r;
  }
  Bivariate operator*(const Bivariate& o) const {
    Bivariate r;
    for (int a = 0; a < 5; ++a)
      for (int b = 0; a + b < 5; ++b)
        for (int a2 = 0; a + a2 < 5; ++a2)
          for (int b2 = 0; a + a2 + b + b2 < 5; ++b2) r.c[a + a2][b + b2] += c[a][b] * o.c[a2][b2];
    return r;
  }
  Bivariate operator*(double f) const {
    Bivariate r = *this;
    for (auto& row : r.c)
      for (double& x : row) x *= f;
    return r;
  }
  // d^a/ds^a d^b/dt^b at (0, 0).
  double partial(int a, int b) const {
    return std::tgamma(a + 1.0) * std::tgamma(b + 1.0) * c[a][b];
  }
};

struct PolynomialGerm {
  int valence = 5;
  bool regular = false;                    // equal sector angles, unit chart directions
  std::vector<double> sector_angles = {};  // radians; if given, instead of the default angles
  // f(x, y) = sum f[a][b] x^a y^b, no constant or linear terms: N = Q e_z at O.
  std::array<std::array<double, 5>, 5> f{{{0, 0, 0.5, 0.05, -0.06},
                                          {0, -0.3, 0.15, 0.03, 0},
                                          {0.4, -0.1, 0.04, 0, 0},
                                          {0.2, -0.07, 0, 0, 0},
                                          {0.1, 0, 0, 0, 0}}};
  Eigen::Vector3d origin = Eigen::Vector3d(0.3, -0.2, 0.5);
  Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();

  double angle(int i) const {
    if (!sector_angles.empty()) {
      double before = 0.2;
      for (int k = 0; k < i; ++k) before += sector_angles[k];
      return before;
    }
    if (regular) return 2.0 * std::numbers::pi * i / valence;
    double total = 0.0, before = 0.0;
    for (int k = 0; k < valence; ++k) {
      const double w = 1.0 + 0.25 * std::sin(1.7 * k + 0.5);
      if (k < i) before += w;
      total += w;
    }
    return 2.0 * std::numbers::pi * before / total + 0.2;
  }
  // gamma_i(s) = sum_k g_k s^k in the (x, y) plane.
  std::array<Eigen::Vector2d, 5> edge_chart(int i) const {
    const double a = angle(i), length = regular ? 1.0 : 0.8 + 0.3 * std::cos(2.3 * i);
    const Eigen::Vector2d along(std::cos(a), std::sin(a)), across(-std::sin(a), std::cos(a));
    return {Eigen::Vector2d::Zero(), length * along, 0.3 * along + 0.2 * std::sin(i + 1.0) * across,
            0.1 * std::cos(3.0 * i) * along - 0.15 * across, 0.05 * along + 0.07 * across};
  }

  // Components x, y of sigma_i as bivariate polynomials.
  std::array<Bivariate, 2> sector_chart(int i) const {
    const auto gi = edge_chart(i), gj = edge_chart((i + 1) % valence);
    std::array<Bivariate, 2> chart;
    for (int m = 0; m < 2; ++m) {
      for (int k = 1; k < 5; ++k) {
        chart[m].c[k][0] += gi[k][m];
        chart[m].c[0][k] += gj[k][m];
      }
      chart[m].c[1][1] += 0.3 * std::sin(2.0 * i + m);
      chart[m].c[2][1] += 0.2 * std::cos(i + 2.0 * m);
      chart[m].c[1][2] += -0.1 * std::sin(3.0 * i + m + 1.0);
      chart[m].c[2][2] += 0.05 * std::cos(i - m);
    }
    return chart;
  }

  // The sector patch P_i as three bivariate polynomials.
  std::array<Bivariate, 3> patch(int i) const {
    const auto chart = sector_chart(i);
    Bivariate height;
    std::array<Bivariate, 5> x_power, y_power;
    x_power[0].c[0][0] = y_power[0].c[0][0] = 1.0;
    for (int k = 1; k < 5; ++k) {
      x_power[k] = x_power[k - 1] * chart[0];
      y_power[k] = y_power[k - 1] * chart[1];
    }
    for (int a = 0; a < 5; ++a)
      for (int b = 0; a + b < 5; ++b) height = height + x_power[a] * y_power[b] * f[a][b];
    std::array<Bivariate, 3> result;
    const std::array<Bivariate, 3> local = {chart[0], chart[1], height};
    for (int r = 0; r < 3; ++r) {
      for (int m = 0; m < 3; ++m) result[r] = result[r] + local[m] * rotation(r, m);
      result[r].c[0][0] += origin[r];
    }
    return result;
  }

  static Eigen::Vector3d partial(const std::array<Bivariate, 3>& p, int a, int b) {
    return {p[0].partial(a, b), p[1].partial(a, b), p[2].partial(a, b)};
  }

  Eigen::Vector3d normal() const { return rotation.col(2); }

  VertexJets jets() const {
    VertexJets result{origin, normal(), {}, {}, {}};
    for (int i = 0; i < valence; ++i) {
      const auto p = patch(i);
      result.tangents.push_back(partial(p, 1, 0));
      result.second_derivatives.push_back(partial(p, 2, 0));
      result.twists.push_back(partial(p, 1, 1));
    }
    return result;
  }
};

}  // namespace meshspline::coons::testing
