#include "coons/g2_vertex_condition.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <numbers>
#include <random>

namespace meshspline::coons {
namespace {

using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;

// Random jets at a valence-n vertex: a random normal, tangents at random angles (every sector
// angle in (0, pi)) and lengths, random second derivatives and twists.
VertexJets random_jets(int n, std::mt19937& random) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Vector3d normal = Vector3d(unit(random), unit(random), unit(random)).normalized();
  const Vector3d e1 = normal.unitOrthogonal();
  const Vector3d e2 = normal.cross(e1);
  std::vector<double> angles;
  for (;;) {
    std::vector<double> gaps(n);
    double total = 0.0;
    for (double& gap : gaps) total += gap = 0.5 + 0.5 * (unit(random) + 1.0);
    angles.assign(1, unit(random));
    bool valid = true;
    for (int i = 0; i + 1 < n; ++i)
      angles.push_back(angles.back() + gaps[i] * 2 * std::numbers::pi / total);
    for (double gap : gaps)
      valid = valid && gap * 2 * std::numbers::pi / total < 0.95 * std::numbers::pi;
    if (valid) break;
  }
  VertexJets jets{Vector3d(unit(random), unit(random), unit(random)), normal, {}, {}, {}};
  for (int i = 0; i < n; ++i) {
    const double length = 0.5 + unit(random) + 1.0;
    jets.tangents.push_back(length * (std::cos(angles[i]) * e1 + std::sin(angles[i]) * e2));
    jets.second_derivatives.emplace_back(unit(random), unit(random), unit(random));
    jets.twists.emplace_back(unit(random), unit(random), unit(random));
  }
  return jets;
}

// The paper's homogeneous condition matrix M_H (Sec. 3.6): for each edge pair (S_i, S_j),
// [C^_ii, C^_ij, C^_jj] = M_{ij->jk} [C^_jj, C^_jk, C^_kk], without the identity last row. With
// V_i = a V_j + b V_k (up to the sign of Eq. 2, which the quadratic form ignores), the rows are
// C^_ii - (a^2 C^_jj + 2ab C^_jk + b^2 C^_kk) and C^_ij - (a C^_jj + b C^_jk) (Eq. 6).
MatrixXd homogeneous_condition_matrix(const VertexJets& jets) {
  const int n = jets.valence();
  MatrixXd m = MatrixXd::Zero(2 * n, 2 * n);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n, k = (i + 2) % n;
    Eigen::Matrix<double, 3, 2> basis;
    basis << jets.tangents[j], jets.tangents[k];
    const Eigen::Vector2d ab = basis.colPivHouseholderQr().solve(jets.tangents[i]);
    const double a = ab.x(), b = ab.y();
    m(2 * i, 2 * i) += 1.0;
    m(2 * i, 2 * j) -= a * a;
    m(2 * i, 2 * j + 1) -= 2.0 * a * b;
    m(2 * i, 2 * k) -= b * b;
    m(2 * i + 1, 2 * i + 1) += 1.0;
    m(2 * i + 1, 2 * j) -= a;
    m(2 * i + 1, 2 * j + 1) -= b;
  }
  return m;
}

TEST(G2VertexCondition, HomogeneousMatrixHasRankTwoNMinusThreeWithNullSpaceSpanB) {
  std::mt19937 random(7);
  for (int n = 3; n <= 12; ++n) {
    for (int trial = 0; trial < 20; ++trial) {
      const VertexJets jets = random_jets(n, random);
      const MatrixXd m = homogeneous_condition_matrix(jets);
      const VectorXd sigma = Eigen::JacobiSVD<MatrixXd>(m).singularValues();
      // rank 2n-3: a clear gap between sigma_{2n-4} (0-based) and sigma_{2n-3}.
      EXPECT_GT(sigma[2 * n - 4] / sigma[0], 1e-6) << "n=" << n;
      EXPECT_LT(sigma[2 * n - 3] / sigma[0], 1e-13) << "n=" << n;
      const MatrixXd basis = g2_consistent_basis(jets);
      EXPECT_LT((m * basis).norm(), 1e-13 * m.norm() * basis.norm()) << "n=" << n;
      EXPECT_EQ(basis.colPivHouseholderQr().rank(), 3);
    }
  }
}

// The paper's procedure: minimum-norm Delta with M_H (x + Delta) = 0 (general solution plus the
// pseudoinverse step of Sec. 3.6 = the minimum-norm solution of M_H Delta = -M_H x).
TEST(G2VertexCondition, ProjectionMatchesThePapersMinimumNormCorrection) {
  std::mt19937 random(11);
  for (int n = 3; n <= 12; ++n) {
    for (int trial = 0; trial < 20; ++trial) {
      const VertexJets jets = random_jets(n, random);
      const MatrixXd m = homogeneous_condition_matrix(jets);
      const VectorXd x = normal_components(jets);
      Eigen::CompleteOrthogonalDecomposition<MatrixXd> decomposition(m);
      decomposition.setThreshold(1e-10);
      ASSERT_EQ(decomposition.rank(), 2 * n - 3);
      const VectorXd delta = decomposition.solve(VectorXd(-m * x));
      const VertexJets adjusted = adjust_to_g2(jets);
      EXPECT_LT((normal_components(adjusted) - (x + delta)).norm(), 1e-12 * (1.0 + x.norm()))
          << "n=" << n;
      EXPECT_LT((m * normal_components(adjusted)).norm(), 1e-12 * m.norm() * x.norm());
      EXPECT_LT(g2_vertex_residual(adjusted), 1e-14 * x.norm()) << "n=" << n;
      EXPECT_GT(g2_vertex_residual(jets), 1e-3);
      // Only normal components move.
      for (int i = 0; i < n; ++i) {
        const Vector3d moved = adjusted.second_derivatives[i] - jets.second_derivatives[i];
        const Vector3d moved_twist = adjusted.twists[i] - jets.twists[i];
        EXPECT_LT(moved.cross(jets.normal).norm(), 1e-15 * (1.0 + moved.norm()));
        EXPECT_LT(moved_twist.cross(jets.normal).norm(), 1e-15 * (1.0 + moved_twist.norm()));
      }
    }
  }
}

// Jets whose normal components come from one tensor K satisfy the condition; the adjustment
// leaves them where they are, and recovers K.
TEST(G2VertexCondition, ConsistentJetsDoNotMove) {
  std::mt19937 random(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int n = 3; n <= 12; ++n) {
    VertexJets jets = random_jets(n, random);
    const Eigen::Matrix<double, 3, 2> plane = tangent_plane_basis(jets.normal, jets.tangents[0]);
    Eigen::Matrix2d k;
    k << unit(random), unit(random), 0.0, unit(random);
    k(1, 0) = k(0, 1);
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d a = plane.transpose() * jets.tangents[i];
      const Eigen::Vector2d b = plane.transpose() * jets.tangents[(i + 1) % n];
      const auto tangential = [&](const Vector3d& c) {
        return Vector3d(c - c.dot(jets.normal) * jets.normal);
      };
      jets.second_derivatives[i] =
          tangential(jets.second_derivatives[i]) + a.dot(k * a) * jets.normal;
      jets.twists[i] = tangential(jets.twists[i]) + a.dot(k * b) * jets.normal;
    }
    EXPECT_LT(g2_vertex_residual(jets), 1e-14);
    const VertexJets adjusted = adjust_to_g2(jets);
    for (int i = 0; i < n; ++i) {
      EXPECT_LT((adjusted.second_derivatives[i] - jets.second_derivatives[i]).norm(), 1e-14);
      EXPECT_LT((adjusted.twists[i] - jets.twists[i]).norm(), 1e-14);
    }
    const Vector3d form = second_fundamental_form(jets);
    EXPECT_LT((form - Vector3d(k(0, 0), k(0, 1), k(1, 1))).norm(), 1e-13);
  }
}

}  // namespace
}  // namespace meshspline::coons
