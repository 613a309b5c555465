#include "spline/surface_approximation.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <string>
#include <tuple>
#include <vector>

#include "base/parallel_for_lowest_error.hpp"
#include "meshspline/error.hpp"
#include "spline/grid_partials.hpp"
#include "spline/parameter_samples.hpp"

namespace meshspline::spline {
namespace {

using Eigen::Vector3d;

constexpr int kMaxSpans = 16;
constexpr int kCheckSamples = 33;

// Clamped uniform knots of kApproximationDegree with `spans` spans over [a, b].
std::vector<double> uniform_knots(double a, double b, int spans) {
  std::vector<double> knots(kApproximationDegree + 1, a);
  for (int k = 1; k < spans; ++k) knots.push_back(a + (b - a) * k / spans);
  knots.insert(knots.end(), kApproximationDegree + 1, b);
  return knots;
}

// Parameters of the m fitting samples over [a, b], both ends exactly.
std::vector<double> samples(double a, double b, int m) {
  std::vector<double> t(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k) t[k] = sample_parameter(k, m, a, b);
  return t;
}

// basis(k, i) = N_i(t_k) for the n = knots.size() - degree - 1 functions.
Eigen::MatrixXd basis_matrix(const std::vector<double>& knots, const std::vector<double>& t) {
  const int n = static_cast<int>(knots.size()) - kApproximationDegree - 1;
  const GridBasis values = grid_basis(knots, kApproximationDegree, t, 0);
  Eigen::MatrixXd basis = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(t.size()), n);
  for (std::size_t k = 0; k < t.size(); ++k) {
    for (int r = 0; r <= kApproximationDegree; ++r)
      basis(static_cast<Eigen::Index>(k), values.span[k] - kApproximationDegree + r) =
          values.weight(k, 0, r);
  }
  return basis;
}

// The control points of the least-squares curve through points (rows of `values`) at the rows of
// `basis`, its ends and end derivatives held: Q_0 = first, Q_1 = first + h / p start_tangent,
// Q_{n-2} = last - h / p end_tangent, Q_{n-1} = last (h the end spans' length), so that the
// patches' corners keep their tangent planes; the rest fitted.
std::vector<Vector3d> fit_side(const Eigen::MatrixXd& basis, Eigen::MatrixXd values,
                               const Vector3d& first, const Vector3d& start_tangent,
                               const Vector3d& last, const Vector3d& end_tangent, double h) {
  const Eigen::Index n = basis.cols();
  std::vector<Vector3d> points(static_cast<std::size_t>(n));
  points[0] = first;
  points[1] = first + h / kApproximationDegree * start_tangent;
  points[n - 2] = last - h / kApproximationDegree * end_tangent;
  points[n - 1] = last;
  if (n == 4) return points;
  for (const Eigen::Index held : {Eigen::Index{0}, Eigen::Index{1}, n - 2, n - 1})
    values -= basis.col(held) * points[held].transpose();
  const Eigen::MatrixXd inner = basis.middleCols(2, n - 4).colPivHouseholderQr().solve(values);
  for (Eigen::Index i = 2; i < n - 2; ++i) points[i] = inner.row(i - 2).transpose();
  return points;
}

}  // namespace

BSplineSurface approximate_surface(const BSplineSurface& s, int spans) {
  if (spans < 1 || spans > kMaxSpans) {
    throw InputError("the approximation takes 1 to " + std::to_string(kMaxSpans) +
                     " spans per patch side, not " + std::to_string(spans));
  }
  const int n = spans + kApproximationDegree;
  const int m = 4 * spans + 1;
  const std::vector<double> knots_u = uniform_knots(s.u_start(), s.u_end(), spans);
  const std::vector<double> knots_v = uniform_knots(s.v_start(), s.v_end(), spans);
  const std::vector<double> us = samples(s.u_start(), s.u_end(), m);
  const std::vector<double> vs = samples(s.v_start(), s.v_end(), m);
  const Eigen::MatrixXd bu = basis_matrix(knots_u, us), bv = basis_matrix(knots_v, vs);
  std::vector<Vector3d> grid(static_cast<std::size_t>(m * m));
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b) grid[a * m + b] = s.evaluate(us[a], vs[b]);
  const auto at = [&](int a, int b) -> const Vector3d& { return grid[a * m + b]; };

  std::vector<Vector3d> net(static_cast<std::size_t>(n * n));
  const auto point = [&](int i, int j) -> Vector3d& { return net[i * n + j]; };
  // The sides, each from its own samples only: v = v_start and v_end along u, u = u_start and
  // u_end along v.
  const double hu = (s.u_end() - s.u_start()) / spans, hv = (s.v_end() - s.v_start()) / spans;
  for (const int b : {0, m - 1}) {
    Eigen::MatrixXd values(m, 3);
    for (int a = 0; a < m; ++a) values.row(a) = at(a, b).transpose();
    const std::vector<Vector3d> side =
        fit_side(bu, values, at(0, b), s.derivatives(us[0], vs[b], 1, 0)(1, 0), at(m - 1, b),
                 s.derivatives(us[m - 1], vs[b], 1, 0)(1, 0), hu);
    for (int i = 0; i < n; ++i) point(i, b == 0 ? 0 : n - 1) = side[i];
  }
  for (const int a : {0, m - 1}) {
    Eigen::MatrixXd values(m, 3);
    for (int b = 0; b < m; ++b) values.row(b) = at(a, b).transpose();
    const std::vector<Vector3d> side =
        fit_side(bv, values, at(a, 0), s.derivatives(us[a], vs[0], 0, 1)(0, 1), at(a, m - 1),
                 s.derivatives(us[a], vs[m - 1], 0, 1)(0, 1), hv);
    for (int j = 0; j < n; ++j) point(a == 0 ? 0 : n - 1, j) = side[j];
  }
  // The second ring from the cross-boundary derivatives along the four sides, one least-squares
  // system (the four points next to the corners take part in two sides): along v = v_start,
  // S_v = (p / h_v) sum_i N_i(u) (P_i1 - P_i0) with h_v the first span's length; likewise the
  // other sides. So the tangent planes along a side follow the patch's own, and two patches
  // that share a side meet G1 to the accuracy of these fits.
  const auto ring_index = [&](int i, int j) {
    const bool ring = (i == 1 || i == n - 2 || j == 1 || j == n - 2) && i >= 1 && j >= 1 &&
                      i <= n - 2 && j <= n - 2;
    return ring ? i * n + j : -1;
  };
  std::vector<int> unknown(static_cast<std::size_t>(n * n), -1);
  int unknowns = 0;
  for (int i = 1; i < n - 1; ++i)
    for (int j = 1; j < n - 1; ++j)
      if (ring_index(i, j) >= 0) unknown[i * n + j] = unknowns++;
  Eigen::MatrixXd ring_system = Eigen::MatrixXd::Zero(4 * m, unknowns);
  Eigen::MatrixXd ring_values(4 * m, 3);
  int row = 0;
  // Side (fixed index of the side's line, the second line, the direction along it).
  for (const auto& [along_u, side_line, second_line] :
       {std::tuple{true, 0, 1}, std::tuple{true, n - 1, n - 2}, std::tuple{false, 0, 1},
        std::tuple{false, n - 1, n - 2}}) {
    const Eigen::MatrixXd& basis = along_u ? bu : bv;
    const double h = along_u ? hv : hu;
    const double sign = side_line == 0 ? 1.0 : -1.0;  // P_second - P_side = sign h / p S_cross
    for (int k = 0; k < m; ++k, ++row) {
      const double u = along_u ? us[k] : (side_line == 0 ? s.u_start() : s.u_end());
      const double v = along_u ? (side_line == 0 ? s.v_start() : s.v_end()) : vs[k];
      const SurfacePartials d = s.derivatives(u, v, 1, 1);
      Vector3d rest = sign * h / kApproximationDegree * (along_u ? d(0, 1) : d(1, 0));
      for (int r = 0; r < n; ++r) {
        const double w = basis(k, r);
        if (w == 0.0) continue;
        const int i2 = along_u ? r : second_line, j2 = along_u ? second_line : r;
        const int i1 = along_u ? r : side_line, j1 = along_u ? side_line : r;
        rest += w * point(i1, j1);
        if (unknown[i2 * n + j2] >= 0) {
          ring_system(row, unknown[i2 * n + j2]) += w;
        } else {
          rest -= w * point(i2, j2);
        }
      }
      ring_values.row(row) = rest.transpose();
    }
  }
  const Eigen::MatrixXd ring = ring_system.colPivHouseholderQr().solve(ring_values);
  for (int i = 1; i < n - 1; ++i)
    for (int j = 1; j < n - 1; ++j)
      if (unknown[i * n + j] >= 0) point(i, j) = ring.row(unknown[i * n + j]).transpose();

  // The points inside the ring by least squares on the whole grid, the rest held.
  const int inner = n - 4;
  if (inner > 0) {
    Eigen::MatrixXd system = Eigen::MatrixXd::Zero(m * m, inner * inner);
    Eigen::MatrixXd values(m * m, 3);
    for (int a = 0; a < m; ++a) {
      for (int b = 0; b < m; ++b) {
        Vector3d rest = at(a, b);
        for (int i = 0; i < n; ++i) {
          for (int j = 0; j < n; ++j) {
            const double w = bu(a, i) * bv(b, j);
            if (w == 0.0) continue;
            if (i >= 2 && j >= 2 && i <= n - 3 && j <= n - 3) {
              system(a * m + b, (i - 2) * inner + (j - 2)) = w;
            } else {
              rest -= w * point(i, j);
            }
          }
        }
        values.row(a * m + b) = rest.transpose();
      }
    }
    const Eigen::MatrixXd solved = system.colPivHouseholderQr().solve(values);
    for (int i = 2; i < n - 2; ++i)
      for (int j = 2; j < n - 2; ++j)
        point(i, j) = solved.row((i - 2) * inner + (j - 2)).transpose();
  }
  return BSplineSurface(kApproximationDegree, kApproximationDegree, knots_u, knots_v, n, n,
                        std::move(net));
}

PatchApproximation approximate_patches(const PatchSet& patches, int spans) {
  PatchApproximation result;
  result.patches = patches;
  std::vector<double> distance(patches.patches.size(), 0.0);
  base::parallel_for_lowest_error(patches.patches.size(), [&](std::size_t p) {
    const BSplineSurface& s = patches.patches[p].surface;
    const BSplineSurface fit = approximate_surface(s, spans);
    for (const double u : samples(s.u_start(), s.u_end(), kCheckSamples)) {
      for (const double v : samples(s.v_start(), s.v_end(), kCheckSamples))
        distance[p] = std::max(distance[p], (fit.evaluate(u, v) - s.evaluate(u, v)).norm());
    }
    result.patches.patches[p].surface = fit;
  });
  for (const double d : distance) result.largest_distance = std::max(result.largest_distance, d);
  return result;
}

}  // namespace meshspline::spline
