#include "spline/interior_fairing.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <tuple>
#include <vector>

#include "spline/span_basis.hpp"

namespace meshspline::spline {
namespace {

// gram[k](i, j) = integral of N_i^(k) N_j^(k), exact (degree + 1 nodes per span).
using LineGrams = std::array<Eigen::MatrixXd, 3>;
LineGrams line_grams(const std::vector<double>& knots, int degree) {
  const SpanBasis basis = span_basis(knots, degree, gauss_legendre(degree + 1));
  LineGrams gram;
  for (int k = 0; k <= 2; ++k)
    gram[k] = basis.values[k].transpose() * basis.weights.asDiagonal() * basis.values[k];
  return gram;
}

// A spline space, the band its continuity fixes and the aspect step: 2 log2(alpha / beta)
// rounded, in [-6, 6].
struct Space {
  int degree_u, degree_v;
  std::vector<double> knots_u, knots_v;
  int band, aspect;
  auto key() const { return std::tie(degree_u, degree_v, knots_u, knots_v, band, aspect); }
  bool operator<(const Space& other) const { return key() < other.key(); }
};

bool is_free(const Space& s, int count_u, int count_v, int i, int j) {
  return i >= s.band && i < count_u - s.band && j >= s.band && j < count_v - s.band;
}

// The map from the fixed control points (in the order of the net) to the free ones that
// minimizes integral |S_uu|^2 + 2 r^2 |S_uv|^2 + r^4 |S_vv|^2 du dv, r = 2^(aspect / 2): the
// energy in the plane (alpha u, beta v), r = alpha / beta, up to a factor.
Eigen::MatrixXd fairing_map(const Space& s) {
  const LineGrams gu = line_grams(s.knots_u, s.degree_u), gv = line_grams(s.knots_v, s.degree_v);
  const int count_u = static_cast<int>(gu[0].rows()), count_v = static_cast<int>(gv[0].rows());
  const double r2 = std::exp2(s.aspect);
  std::vector<int> free_points, fixed_points;
  for (int i = 0; i < count_u; ++i) {
    for (int j = 0; j < count_v; ++j)
      (is_free(s, count_u, count_v, i, j) ? free_points : fixed_points).push_back(i * count_v + j);
  }
  const auto energy = [&](int p, int q) {
    const int i = p / count_v, j = p % count_v, k = q / count_v, l = q % count_v;
    return gu[2](i, k) * gv[0](j, l) + 2 * r2 * gu[1](i, k) * gv[1](j, l) +
           r2 * r2 * gu[0](i, k) * gv[2](j, l);
  };
  const int nf = static_cast<int>(free_points.size()), nb = static_cast<int>(fixed_points.size());
  Eigen::MatrixXd ff(nf, nf), fb(nf, nb);
  for (int a = 0; a < nf; ++a) {
    for (int b = 0; b < nf; ++b) ff(a, b) = energy(free_points[a], free_points[b]);
    for (int b = 0; b < nb; ++b) fb(a, b) = energy(free_points[a], fixed_points[b]);
  }
  return -ff.llt().solve(fb);
}

// Made once per space, for any thread (the same map whichever thread asks first).
const Eigen::MatrixXd& fairing_map_for(const Space& space) {
  static std::mutex mutex;
  static std::map<Space, std::unique_ptr<const Eigen::MatrixXd>> maps;
  const std::lock_guard<std::mutex> lock(mutex);
  std::unique_ptr<const Eigen::MatrixXd>& map = maps[space];
  if (!map) map = std::make_unique<const Eigen::MatrixXd>(fairing_map(space));
  return *map;
}

double mean_side_length(const BSplineSurface& s, bool along_u) {
  const int m = s.count_u() - 1, n = s.count_v() - 1;
  const auto p = [&](int i, int j) { return s.control_point(i, j); };
  return along_u ? ((p(m, 0) - p(0, 0)).norm() + (p(m, n) - p(0, n)).norm()) / 2
                 : ((p(0, n) - p(0, 0)).norm() + (p(m, n) - p(m, 0)).norm()) / 2;
}

}  // namespace

BSplineSurface faired_interior(BSplineSurface patch, int band) {
  const int count_u = patch.count_u(), count_v = patch.count_v();
  const double alpha = mean_side_length(patch, true), beta = mean_side_length(patch, false);
  if (count_u <= 2 * band || count_v <= 2 * band || !(alpha > 0) || !(beta > 0)) return patch;
  const double aspect = std::clamp(std::round(2 * std::log2(alpha / beta)), -6.0, 6.0);
  const Space space{
      patch.degree_u(),        patch.degree_v(), patch.knots_u(), patch.knots_v(), band,
      static_cast<int>(aspect)};
  const Eigen::MatrixXd& map = fairing_map_for(space);
  Eigen::MatrixXd fixed(map.cols(), 3);
  int row = 0;
  for (int i = 0; i < count_u; ++i) {
    for (int j = 0; j < count_v; ++j) {
      if (!is_free(space, count_u, count_v, i, j))
        fixed.row(row++) = patch.control_point(i, j).transpose();
    }
  }
  // Column by column: one pass over the map, with no packing of it (a GEMM would copy it).
  Eigen::MatrixXd inner = Eigen::MatrixXd::Zero(map.rows(), 3);
  for (Eigen::Index j = 0; j < map.cols(); ++j) {
    for (int c = 0; c < 3; ++c) inner.col(c) += fixed(j, c) * map.col(j);
  }
  std::vector<Eigen::Vector3d> points = patch.control_points();
  row = 0;
  for (int i = band; i < count_u - band; ++i) {
    for (int j = band; j < count_v - band; ++j)
      points[i * count_v + j] = inner.row(row++).transpose();
  }
  return BSplineSurface(patch.degree_u(), patch.degree_v(), patch.knots_u(), patch.knots_v(),
                        count_u, count_v, std::move(points));
}

}  // namespace meshspline::spline
