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

// Least squares over the control points first..last of each direction with the others fixed:
// B_in X B_in^T = F - B P_fixed B^T, a tensor-product problem that separates by direction.
void fit_block(const IdwPatch& patch, const std::vector<double>& sites, const Eigen::MatrixXd& b,
               int first, int last, std::vector<Eigen::Vector3d>& net) {
  const int count = static_cast<int>(b.cols()), inner = last - first + 1;
  if (inner <= 0) return;
  const Eigen::Index m = static_cast<Eigen::Index>(sites.size());
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(b.middleCols(first, inner));
  std::vector<Eigen::Vector3d> samples(static_cast<std::size_t>(m * m));
  for (Eigen::Index i = 0; i < m; ++i)
    for (Eigen::Index j = 0; j < m; ++j)
      samples[static_cast<std::size_t>(i * m + j)] =
          patch.position(sites[static_cast<std::size_t>(i)], sites[static_cast<std::size_t>(j)]);
  for (int c = 0; c < 3; ++c) {
    Eigen::MatrixXd fixed(count, count);
    for (int i = 0; i < count; ++i)
      for (int j = 0; j < count; ++j) {
        const bool unknown = i >= first && i <= last && j >= first && j <= last;
        fixed(i, j) = unknown ? 0.0 : net[static_cast<std::size_t>(i * count + j)](c);
      }
    Eigen::MatrixXd f(m, m);
    for (Eigen::Index i = 0; i < m; ++i)
      for (Eigen::Index j = 0; j < m; ++j)
        f(i, j) = samples[static_cast<std::size_t>(i * m + j)](c);
    f -= b * fixed * b.transpose();
    const Eigen::MatrixXd x = qr.solve(Eigen::MatrixXd(qr.solve(f).transpose())).transpose();
    for (int i = 0; i < inner; ++i)
      for (int j = 0; j < inner; ++j)
        net[static_cast<std::size_t>((first + i) * count + first + j)](c) = x(i, j);
  }
}

// The control points of a curve on the fit's knots, least squares to the values g(site) at the
// sites, with its end points fixed to g(0) and g(1).
template <class G>
std::vector<Eigen::Vector3d> fit_curve(const G& g, const std::vector<double>& sites,
                                       const Eigen::MatrixXd& b) {
  const Eigen::Index count = b.cols(), m = static_cast<Eigen::Index>(sites.size());
  std::vector<Eigen::Vector3d> q(static_cast<std::size_t>(count));
  q.front() = g(0.0);
  q.back() = g(1.0);
  Eigen::MatrixXd f(m, 3);
  for (Eigen::Index r = 0; r < m; ++r)
    f.row(r) =
        (g(sites[static_cast<std::size_t>(r)]) - b(r, 0) * q.front() - b(r, count - 1) * q.back())
            .transpose();
  const Eigen::MatrixXd x = b.middleCols(1, count - 2).householderQr().solve(f);
  for (Eigen::Index k = 1; k + 1 < count; ++k) q[static_cast<std::size_t>(k)] = x.row(k - 1);
  return q;
}

BSplineSurface fit_with_spans(const IdwPatch& patch, int spans) {
  const IdwSides& s = patch.sides();
  const std::vector<double> ends = breakpoints(spans);
  const std::vector<double> knots = clamped_knots(ends);
  const int count = spans + kDegree, last = count - 1;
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
    at(k, last) = north[k];
    at(0, k) = west[k];
    at(last, k) = east[k];
  }
  const std::vector<double> sites = sample_sites(ends);
  const Eigen::MatrixXd b = collocation(knots, sites);
  // The second rows from the exact cross-boundary derivatives: a clamped cubic has
  // S_v(u, 0) = sum_i N_i(u) (P_i1 - P_i0) 3 / b_1, and likewise at the other sides (b_1 is
  // also the last span's length). Each side's derivative is fitted as a curve with its end
  // values (the adjacent sides' tangents) kept, so both patches sharing an edge fit the same
  // data.
  const double h = ends[1] / kDegree;
  const std::vector<Eigen::Vector3d> d_south =
      fit_curve([&](double t) { return patch.jet(t, 0).sv; }, sites, b);
  const std::vector<Eigen::Vector3d> d_north =
      fit_curve([&](double t) { return patch.jet(t, 1).sv; }, sites, b);
  const std::vector<Eigen::Vector3d> d_west =
      fit_curve([&](double t) { return patch.jet(0, t).su; }, sites, b);
  const std::vector<Eigen::Vector3d> d_east =
      fit_curve([&](double t) { return patch.jet(1, t).su; }, sites, b);
  for (int k = 2; k + 2 < count; ++k) {
    at(k, 1) = at(k, 0) + h * d_south[k];
    at(k, last - 1) = at(k, last) - h * d_north[k];
    at(1, k) = at(0, k) + h * d_west[k];
    at(last - 1, k) = at(last, k) - h * d_east[k];
  }
  // The corner twist points are asked for by both sides at the corner, which disagree where
  // the exact surface is not C1 in its parametrization: the mean of the two.
  at(1, 1) = 0.5 * (at(1, 0) + h * d_south[1] + at(0, 1) + h * d_west[1]);
  at(last - 1, 1) = 0.5 * (at(last - 1, 0) + h * d_south[last - 1] + at(last, 1) - h * d_east[1]);
  at(1, last - 1) = 0.5 * (at(1, last) - h * d_north[1] + at(0, last - 1) + h * d_west[last - 1]);
  at(last - 1, last - 1) = 0.5 * (at(last - 1, last) - h * d_north[last - 1] + at(last, last - 1) -
                                  h * d_east[last - 1]);
  fit_block(patch, sites, b, 2, count - 3, net);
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
