#include "spline/greville_interpolation.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <stdexcept>

#include "spline/basis.hpp"
#include "spline/recent_spaces_cache.hpp"

namespace meshspline::spline {

std::vector<CollocationSite> greville_sites(std::span<const double> knots, int degree) {
  const int count = static_cast<int>(knots.size()) - degree - 1;
  std::vector<CollocationSite> sites;
  sites.reserve(static_cast<std::size_t>(count));
  for (int j = 0; j < count; ++j) {
    if (degree == 0) {
      sites.push_back({0.5 * (knots[j] + knots[j + 1]), KnotSide::kRight});
      continue;
    }
    double sum = 0.0;
    for (int i = j + 1; i <= j + degree; ++i) sum += knots[i];
    // Clamped to [t_{j+1}, t_{j+p}] against rounding, so that it equals a repeated knot exactly.
    const double xi = std::clamp(sum / degree, knots[j + 1], knots[j + degree]);
    // N_j lives on [t_j, t_{j+p+1}): at its right end only its left limit is non-zero.
    sites.push_back({xi, xi < knots[j + degree + 1] ? KnotSide::kRight : KnotSide::kLeft});
  }
  return sites;
}

namespace {

// The sites and the LU factors of the collocation matrix of one spline space. The matrix is
// banded (at most degree + 1 non-zeros per row) and small (tens of rows), so a dense LU with
// partial pivoting is much cheaper than a sparse factorization.
struct Collocation {
  std::vector<CollocationSite> sites;
  Eigen::PartialPivLU<Eigen::MatrixXd> solver;
};

Collocation factor_collocation(int degree, const std::vector<double>& knots) {
  std::vector<CollocationSite> sites = greville_sites(knots, degree);
  const int count = static_cast<int>(sites.size());
  Eigen::MatrixXd matrix = Eigen::MatrixXd::Zero(count, count);
  for (int row = 0; row < count; ++row) {
    const auto [t, side] = sites[static_cast<std::size_t>(row)];
    const int span = find_span(knots, degree, t, side);
    const BasisValues basis = basis_functions(knots, degree, span, t);
    for (int j = 0; j <= degree; ++j) matrix(row, span - degree + j) = basis[j];
  }
  Eigen::PartialPivLU<Eigen::MatrixXd> solver(matrix);
  if ((solver.matrixLU().diagonal().array() == 0.0).any()) {
    throw std::logic_error("Greville collocation matrix is singular");
  }
  return {std::move(sites), std::move(solver)};
}

}  // namespace

CoefficientSpline interpolate_at_greville(
    int degree, std::vector<double> knots, int dimension,
    const std::function<Eigen::RowVectorXd(double, KnotSide)>& f) {
  const Collocation& space = recent_spaces_lookup<Collocation>(
      degree, knots, 0, [&] { return factor_collocation(degree, knots); });
  const int count = static_cast<int>(space.sites.size());
  Eigen::MatrixXd values(count, dimension);
  for (int row = 0; row < count; ++row) {
    const auto [t, side] = space.sites[static_cast<std::size_t>(row)];
    values.row(row) = f(t, side);
  }
  return CoefficientSpline{degree, std::move(knots), space.solver.solve(values)};
}

}  // namespace meshspline::spline
