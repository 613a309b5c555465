#include "spline/bending_energy.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <array>
#include <deque>
#include <memory>
#include <vector>

#include "spline/span_basis.hpp"

namespace meshspline::spline {

namespace {

// The tables of the last spaces asked for on this thread (a build asks for one or two), shared
// so that a caller's tables outlive their eviction.
std::shared_ptr<const SpanBasis> cached_span_basis(const std::vector<double>& knots, int degree,
                                                   int nodes) {
  struct Entry {
    std::vector<double> knots;
    int degree = 0, nodes = 0;
    std::shared_ptr<const SpanBasis> basis;
  };
  thread_local std::deque<Entry> cache;
  for (const Entry& e : cache) {
    if (e.degree == degree && e.nodes == nodes && e.knots == knots) return e.basis;
  }
  if (cache.size() == 4) cache.pop_front();
  cache.push_back(
      {knots, degree, nodes,
       std::make_shared<const SpanBasis>(span_basis(knots, degree, gauss_legendre(nodes)))});
  return cache.back().basis;
}

}  // namespace

double bending_energy(const BSplineSurface& patch, int nodes_per_span) {
  const std::shared_ptr<const SpanBasis> u_basis =
      cached_span_basis(patch.knots_u(), patch.degree_u(), nodes_per_span);
  const std::shared_ptr<const SpanBasis> v_basis =
      cached_span_basis(patch.knots_v(), patch.degree_v(), nodes_per_span);
  const SpanBasis &u = *u_basis, &v = *v_basis;
  // partial[k][l][c](a, b): d^(k+l) S_c / du^k dv^l at node (a, b).
  std::array<std::array<std::array<Eigen::MatrixXd, 3>, 3>, 3> partial;
  Eigen::MatrixXd net(patch.count_u(), patch.count_v());
  for (int c = 0; c < 3; ++c) {
    for (int i = 0; i < patch.count_u(); ++i) {
      for (int j = 0; j < patch.count_v(); ++j) net(i, j) = patch.control_point(i, j)[c];
    }
    for (int k = 0; k <= 2; ++k) {
      const Eigen::MatrixXd along_u = u.values[k] * net;
      for (int l = 0; k + l <= 2; ++l) partial[k][l][c] = along_u * v.values[l].transpose();
    }
  }
  const auto at = [&](int k, int l, int a, int b) {
    return Eigen::Vector3d(partial[k][l][0](a, b), partial[k][l][1](a, b), partial[k][l][2](a, b));
  };
  double energy = 0;
  for (int a = 0; a < u.weights.size(); ++a) {
    for (int b = 0; b < v.weights.size(); ++b) {
      const Eigen::Vector3d su = at(1, 0, a, b), sv = at(0, 1, a, b);
      const Eigen::Vector3d cross = su.cross(sv);
      const double area = cross.norm();
      if (!(area > 0)) continue;
      const Eigen::Vector3d n = cross / area;
      Eigen::Matrix2d first, second;
      first << su.dot(su), su.dot(sv), su.dot(sv), sv.dot(sv);
      second << at(2, 0, a, b).dot(n), at(1, 1, a, b).dot(n), at(1, 1, a, b).dot(n),
          at(0, 2, a, b).dot(n);
      const Eigen::Matrix2d shape = first.inverse() * second;  // k1^2 + k2^2 = tr(shape^2)
      energy += u.weights[a] * v.weights[b] * area * (shape * shape).trace();
    }
  }
  return energy;
}

}  // namespace meshspline::spline
