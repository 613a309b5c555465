#include "coons/second_cross_fairing.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "spline/span_basis.hpp"

namespace meshspline::coons {
namespace {

constexpr int kNodes = 30;  // 10 per knot span of the G2 patch space
using NodeMatrix = Eigen::Matrix<double, kNodes, kNodes>;
using NetMatrix = Eigen::Matrix<double, kG2PatchCount, kG2PatchCount>;

// The quadrature nodes' weights and the basis functions' values and first and second
// derivatives at them (row: node, column: function).
struct QuadratureTables {
  Eigen::Matrix<double, kNodes, 1> weights;
  std::array<Eigen::Matrix<double, kNodes, kG2PatchCount>, 3> basis;
};

const QuadratureTables& quadrature_tables() {
  static const QuadratureTables tables = [] {
    const spline::SpanBasis basis =
        spline::span_basis(g2_patch_knots(), kG2PatchDegree, spline::gauss_legendre(kNodes / 3));
    QuadratureTables t;
    t.weights = basis.weights;
    for (int k = 0; k <= 2; ++k) t.basis[k] = basis.values[k];
    return t;
  }();
  return tables;
}

// d^(k+l) S / du^k dv^l at every node, per coordinate.
std::array<NodeMatrix, 3> partials(const BSplineSurface& s, int k, int l) {
  const QuadratureTables& t = quadrature_tables();
  std::array<NodeMatrix, 3> result;
  for (int c = 0; c < 3; ++c) {
    NetMatrix net;
    for (int i = 0; i < kG2PatchCount; ++i) {
      for (int j = 0; j < kG2PatchCount; ++j) net(i, j) = s.control_point(i, j)[c];
    }
    result[c] = t.basis[k] * net * t.basis[l].transpose();
  }
  return result;
}

// Per node, L with L L^T = G^-1 (G the first fundamental form of `metric`), times the fourth
// root of the node's area weight: |L^T H L|_F^2 summed over the nodes is the thin-plate energy of
// a patch whose second partials are H.
std::vector<Eigen::Matrix2d> frozen_metric(const BSplineSurface& metric) {
  const QuadratureTables& t = quadrature_tables();
  const std::array<NodeMatrix, 3> su = partials(metric, 1, 0), sv = partials(metric, 0, 1);
  std::vector<Eigen::Matrix2d> factors;
  factors.reserve(kNodes * kNodes);
  for (int a = 0; a < kNodes; ++a) {
    for (int b = 0; b < kNodes; ++b) {
      const Eigen::Vector3d u(su[0](a, b), su[1](a, b), su[2](a, b));
      const Eigen::Vector3d v(sv[0](a, b), sv[1](a, b), sv[2](a, b));
      Eigen::Matrix2d g;
      g << u.dot(u), u.dot(v), u.dot(v), v.dot(v);
      const double area = std::sqrt(std::max(g.determinant(), 0.0));
      const Eigen::Matrix2d l = g.inverse().llt().matrixL();
      factors.push_back(std::sqrt(std::sqrt(t.weights[a] * t.weights[b] * area)) * l);
    }
  }
  return factors;
}

// The entries of L^T H L per node and coordinate (off-diagonal times sqrt 2): |r|^2 is the
// frozen thin-plate energy, r linear in the control points.
Eigen::VectorXd energy_residual(const BSplineSurface& s, const std::vector<Eigen::Matrix2d>& l) {
  const std::array<NodeMatrix, 3> suu = partials(s, 2, 0), suv = partials(s, 1, 1),
                                  svv = partials(s, 0, 2);
  Eigen::VectorXd r(kNodes * kNodes * 9);
  int at = 0, node = 0;
  for (int a = 0; a < kNodes; ++a) {
    for (int b = 0; b < kNodes; ++b, ++node) {
      for (int c = 0; c < 3; ++c) {
        Eigen::Matrix2d h;
        h << suu[c](a, b), suv[c](a, b), suv[c](a, b), svv[c](a, b);
        const Eigen::Matrix2d m = l[node].transpose() * h * l[node];
        r[at++] = m(0, 0);
        r[at++] = m(1, 1);
        r[at++] = std::sqrt(2.0) * m(0, 1);
      }
    }
  }
  return r;
}

// Adds a to a'' and b to b'' of the side arriving at corner k, and to c'', d'' of the side
// leaving it what keeps the corner's Sec. 6.6 tangential row, c'' I_i' + d'' T_i - a'' I_j' -
// b'' T_j, as it was.
void move_along(FaceEnds& ends, int k, double a, double b) {
  EdgeEnd& arriving = ends.heads[(k + 3) % 4];
  EdgeEnd& leaving = ends.tails[k];
  const Eigen::Vector3d w = a * arriving.spanning[1] + b * arriving.normal_cross[0];
  arriving.a[2] += a;
  arriving.b[2] += b;
  leaving.c[2] += w.dot(leaving.spanning[1]) / leaving.spanning[1].squaredNorm();
  leaving.d[2] += w.dot(leaving.normal_cross[0]) / leaving.normal_cross[0].squaredNorm();
}

// The free direction d at corner k (0: a'', 1: b''), scaled so that the change of W it makes
// there is `size` long.
std::pair<double, double> direction(const FaceEnds& ends, int k, int d, double size) {
  return d == 0 ? std::pair(size / ends.heads[(k + 3) % 4].spanning[1].norm(), 0.0)
                : std::pair(0.0, size);
}

}  // namespace

G2Patch g2_face_patch(const FaceEnds& ends) {
  std::array<G2Side, 4> sides;
  for (int k = 0; k < 4; ++k) sides[k] = g2_left_side(ends.tails[k], ends.heads[k]);
  return g2_coons_patch(sides);
}

double frozen_thin_plate_energy(const BSplineSurface& patch, const BSplineSurface& metric) {
  return energy_residual(patch, frozen_metric(metric)).squaredNorm();
}

FaceEnds fairest_face_ends(FaceEnds ends) {
  const FaceEnds least_change = ends;
  const BSplineSurface base_patch = g2_face_patch(ends).surface;
  const std::vector<Eigen::Matrix2d> metric = frozen_metric(base_patch);
  const Eigen::VectorXd base = energy_residual(base_patch, metric);
  double size = 0;
  for (const EdgeEnd& e : ends.tails) size += e.spanning[1].norm() / 4;
  // The energy is quadratic in the eight free scalars: its residual is base + columns * y.
  Eigen::Matrix<double, Eigen::Dynamic, 8> columns(base.size(), 8);
  for (int k = 0; k < 4; ++k) {
    for (int d = 0; d < 2; ++d) {
      FaceEnds moved = ends;
      const auto [a, b] = direction(ends, k, d, size);
      move_along(moved, k, a, b);
      columns.col(2 * k + d) = energy_residual(g2_face_patch(moved).surface, metric) - base;
    }
  }
  Eigen::Matrix<double, 8, 8> normal = columns.transpose() * columns;
  if (!(normal.trace() > 0)) return least_change;
  normal.diagonal().array() += 1e-12 * normal.trace() / 8;  // where a direction does not count
  const Eigen::Matrix<double, 8, 1> y = normal.ldlt().solve(-columns.transpose() * base);
  for (int k = 0; k < 4; ++k) {
    const auto [a0, b0] = direction(ends, k, 0, size);
    const auto [a1, b1] = direction(ends, k, 1, size);
    move_along(ends, k, y[2 * k] * a0 + y[2 * k + 1] * a1, y[2 * k] * b0 + y[2 * k + 1] * b1);
  }
  const BSplineSurface fairer = g2_face_patch(ends).surface;
  const double before = base.squaredNorm();
  const double after = frozen_thin_plate_energy(fairer, fairer);
  return after < before ? ends : least_change;
}

}  // namespace meshspline::coons
