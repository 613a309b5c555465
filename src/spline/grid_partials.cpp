#include "spline/grid_partials.hpp"

#include <algorithm>
#include <cassert>

#include "spline/basis.hpp"

namespace meshspline::spline {
namespace {

using Eigen::Vector3d;

// The partial d^(k+l) S / du^k dv^l among the six of GridPartials.
constexpr int partial_index(int k, int l) {
  return (k + l) * (k + l + 1) / 2 + l;
}

}  // namespace

GridBasis grid_basis(const std::vector<double>& knots, int degree, std::span<const double> ts,
                     int order) {
  GridBasis basis{knots, degree, order, {}, {}};
  basis.weights.assign(ts.size() * (order + 1) * (degree + 1), 0.0);
  const int written = std::min(order, degree);
  for (std::size_t a = 0; a < ts.size(); ++a) {
    const int span = spline::find_span(knots, degree, ts[a]);
    const spline::BasisDerivatives ders =
        spline::basis_function_derivatives(knots, degree, span, ts[a], written);
    basis.span.push_back(span);
    for (int k = 0; k <= written; ++k)
      for (int r = 0; r <= degree; ++r)
        basis.weights[(a * (order + 1) + k) * (degree + 1) + r] = ders[k][r];
  }
  return basis;
}

// Along u the rows of control points are contracted as vectors of 3 count_v doubles (axpys the
// compiler vectorizes); along v each sample sums degree_v + 1 points of a contracted row. The
// control points are taken relative to the first, the basis functions summing to one, so that a
// patch far from the origin keeps the digits its offset would take (as BSplineSurface::derivatives
// does).
void grid_partials(const BSplineSurface& s, const GridBasis& u, const GridBasis& v,
                   const GridPartials& out) {
  assert(u.order == v.order);
  const int pu = u.degree, pv = v.degree, order = u.order;
  const Eigen::Index row = 3 * static_cast<Eigen::Index>(s.count_v());
  const double* net = s.control_points().front().data();
  const Vector3d reference = s.control_point(0, 0);
  const Eigen::VectorXd reference_row = reference.replicate(s.count_v(), 1);
  // contracted.col(k): the k-th u-derivative of the curves of the control columns at one u.
  Eigen::MatrixXd contracted(row, order + 1);
  Eigen::VectorXd points(row);
  const std::size_t nv = v.span.size();
  for (std::size_t i = 0; i < u.span.size(); ++i) {
    for (int r = 0; r <= pu; ++r) {
      points =
          Eigen::Map<const Eigen::VectorXd>(net + (u.span[i] - pu + r) * row, row) - reference_row;
      for (int k = 0; k <= order; ++k) {
        if (r == 0) {
          contracted.col(k) = u.weight(i, k, r) * points;
        } else {
          contracted.col(k) += u.weight(i, k, r) * points;
        }
      }
    }
    for (std::size_t j = 0; j < nv; ++j) {
      const std::size_t at = i * nv + j;
      const int first = v.span[j] - pv;
      for (int k = 0; k <= order; ++k) {
        const double* column = contracted.col(k).data() + 3 * first;
        for (int l = 0; k + l <= order; ++l) {
          const double* w = &v.weights[(j * (order + 1) + l) * (pv + 1)];
          double x = 0, y = 0, z = 0;
          for (int r = 0; r <= pv; ++r) {
            x += w[r] * column[3 * r];
            y += w[r] * column[3 * r + 1];
            z += w[r] * column[3 * r + 2];
          }
          out[partial_index(k, l)][at] =
              Vector3d(x, y, z) + (k + l == 0 ? reference : Vector3d::Zero());
        }
      }
    }
  }
}

void grid_partials(const BSplineSurface& s, std::span<const double> us, std::span<const double> vs,
                   int order, const GridPartials& out) {
  grid_partials(s, grid_basis(s.knots_u(), s.degree_u(), us, order),
                grid_basis(s.knots_v(), s.degree_v(), vs, order), out);
}

}  // namespace meshspline::spline
