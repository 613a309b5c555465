#include "biquartic/idw_fit.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "spline/basis.hpp"
#include "spline/bezier_curve.hpp"
#include "spline/knot_insertion.hpp"

namespace meshspline::biquartic {

namespace {

constexpr int kDegree = 3;
constexpr int kPointsPerSpan = 4;
constexpr int kCheckIntervalsPerSpan = 8;
constexpr int kMinCheckIntervals = 64;
constexpr double kGrading = 3;  // cubic: 16 spans instead of 64 for 1e-4 D on cubesphere_2

// Span ends 0 = b_0 < ... < b_spans = 1, graded towards both ends: b_i = (2i / spans)^g / 2 in
// the first half, mirrored in the second.
std::vector<double> breakpoints(int spans) {
  std::vector<double> b(static_cast<std::size_t>(spans) + 1);
  for (int i = 0; 2 * i <= spans; ++i) {
    b[static_cast<std::size_t>(i)] = 0.5 * std::pow(2.0 * i / spans, kGrading);
    b[static_cast<std::size_t>(spans - i)] = 1 - b[static_cast<std::size_t>(i)];
  }
  return b;
}

std::vector<double> clamped_knots(const std::vector<double>& b) {
  std::vector<double> knots(kDegree, 0.0);
  knots.insert(knots.end(), b.begin(), b.end());
  knots.insert(knots.end(), kDegree, 1.0);
  return knots;
}

// The control points of an edge's cubic on the uniform knots (exact up to rounding).
std::vector<Eigen::Vector3d> boundary_row(const HermiteCurve& c, const std::vector<double>& b) {
  const spline::BezierCurve<3> bezier({c.p0, c.p0 + c.t0 / 3, c.p1 - c.t1 / 3, c.p1});
  const std::vector<double> inner(b.begin() + 1, b.end() - 1);
  return spline::refine_knots(spline::to_bspline(bezier), inner).control_points();
}

// Four Chebyshev points per span.
std::vector<double> sample_sites(const std::vector<double>& b) {
  std::vector<double> sites;
  for (std::size_t s = 0; s + 1 < b.size(); ++s)
    for (int k = 0; k < kPointsPerSpan; ++k)
      sites.push_back(b[s] +
                      (b[s + 1] - b[s]) * 0.5 *
                          (1 - std::cos((2 * k + 1) * std::numbers::pi / (2 * kPointsPerSpan))));
  return sites;
}

// Equal intervals in every span, at least kCheckIntervalsPerSpan per span and
// kMinCheckIntervals in all.
std::vector<double> check_sites(const std::vector<double>& b) {
  const int spans = static_cast<int>(b.size()) - 1;
  const int n = std::max(kCheckIntervalsPerSpan, (kMinCheckIntervals + spans - 1) / spans);
  std::vector<double> sites;
  for (std::size_t s = 0; s + 1 < b.size(); ++s)
    for (int k = 0; k < n; ++k) sites.push_back(b[s] + (b[s + 1] - b[s]) * k / n);
  sites.push_back(1.0);
  return sites;
}

// Row r: the basis functions at sites[r].
Eigen::MatrixXd collocation(const std::vector<double>& knots, const std::vector<double>& sites) {
  const int count = static_cast<int>(knots.size()) - kDegree - 1;
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(sites.size()), count);
  for (std::size_t r = 0; r < sites.size(); ++r) {
    const int span = spline::find_span(knots, kDegree, sites[r]);
    const spline::BasisValues n = spline::basis_functions(knots, kDegree, span, sites[r]);
    for (int j = 0; j <= kDegree; ++j) b(static_cast<Eigen::Index>(r), span - kDegree + j) = n[j];
  }
  return b;
}

BSplineSurface fit_with_spans(const IdwPatch& patch, int spans) {
  const IdwSides& s = patch.sides();
  const std::vector<double> ends = breakpoints(spans);
  const std::vector<double> knots = clamped_knots(ends);
  const int count = spans + kDegree;
  // Control net (i along u, j along v); the boundary rows are the edge cubics.
  std::vector<Eigen::Vector3d> net(static_cast<std::size_t>(count * count),
                                   Eigen::Vector3d::Zero());
  const auto at = [&](int i, int j) -> Eigen::Vector3d& {
    return net[static_cast<std::size_t>(i * count + j)];
  };
  const std::vector<Eigen::Vector3d> south = boundary_row(s.south.curve, ends),
                                     north = boundary_row(s.north.curve, ends),
                                     west = boundary_row(s.west.curve, ends),
                                     east = boundary_row(s.east.curve, ends);
  for (int k = 0; k < count; ++k) {
    at(k, 0) = south[k];
    at(k, count - 1) = north[k];
    at(0, k) = west[k];
    at(count - 1, k) = east[k];
  }
  const std::vector<double> sites = sample_sites(ends);
  const Eigen::MatrixXd b = collocation(knots, sites);
  const Eigen::Index m = static_cast<Eigen::Index>(sites.size()), inner = count - 2;
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(b.middleCols(1, inner));
  for (int c = 0; c < 3; ++c) {
    // Residual of the samples after the boundary rows' contribution: F - B P_ring B^T.
    Eigen::MatrixXd ring(count, count);
    for (int i = 0; i < count; ++i)
      for (int j = 0; j < count; ++j) ring(i, j) = at(i, j)(c);
    Eigen::MatrixXd f(m, m);
    for (Eigen::Index i = 0; i < m; ++i)
      for (Eigen::Index j = 0; j < m; ++j)
        f(i, j) = patch.position(sites[static_cast<std::size_t>(i)],
                                 sites[static_cast<std::size_t>(j)])(c);
    f -= b * ring * b.transpose();
    // The tensor-product least-squares problem B_in X B_in^T = f separates by direction.
    const Eigen::MatrixXd x = qr.solve(Eigen::MatrixXd(qr.solve(f).transpose())).transpose();
    for (Eigen::Index i = 0; i < inner; ++i)
      for (Eigen::Index j = 0; j < inner; ++j)
        at(static_cast<int>(i) + 1, static_cast<int>(j) + 1)(c) = x(i, j);
  }
  return BSplineSurface(kDegree, kDegree, knots, knots, count, count, std::move(net));
}

}  // namespace

double idw_fit_error(const IdwPatch& patch, const BSplineSurface& fit, int spans) {
  const std::vector<double> sites = check_sites(breakpoints(spans));
  double error = 0;
  for (const double u : sites)
    for (const double v : sites)
      error = std::max(error, (fit.evaluate(u, v) - patch.position(u, v)).norm());
  return error;
}

IdwFit fit_idw_patch(const IdwPatch& patch, const IdwFitOptions& options) {
  IdwFit fit;
  for (int spans = 1;; spans *= 2) {
    fit.surface = fit_with_spans(patch, spans);
    fit.spans = spans;
    fit.error = idw_fit_error(patch, fit.surface, spans);
    if (fit.error <= options.tolerance || 2 * spans > options.max_spans) return fit;
  }
}

}  // namespace meshspline::biquartic
