#include "spline/greville_interpolation.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <stdexcept>

#include "spline/basis.hpp"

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

CoefficientSpline interpolate_at_greville(
    int degree, std::vector<double> knots, int dimension,
    const std::function<Eigen::RowVectorXd(double, KnotSide)>& f) {
  const std::vector<CollocationSite> sites = greville_sites(knots, degree);
  const int count = static_cast<int>(sites.size());
  // The collocation matrix is banded (at most degree + 1 non-zeros per row) and small (tens of
  // rows), so a dense LU with partial pivoting is much cheaper than a sparse factorization.
  Eigen::MatrixXd collocation = Eigen::MatrixXd::Zero(count, count);
  Eigen::MatrixXd values(count, dimension);
  for (int row = 0; row < count; ++row) {
    const auto [t, side] = sites[static_cast<std::size_t>(row)];
    const int span = find_span(knots, degree, t, side);
    const BasisValues basis = basis_functions(knots, degree, span, t);
    for (int j = 0; j <= degree; ++j) collocation(row, span - degree + j) = basis[j];
    values.row(row) = f(t, side);
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd> solver(collocation);
  if ((solver.matrixLU().diagonal().array() == 0.0).any()) {
    throw std::logic_error("Greville collocation matrix is singular");
  }
  return CoefficientSpline{degree, std::move(knots), solver.solve(values)};
}

}  // namespace meshspline::spline
