#include "analysis/grid_jets.hpp"

#include <algorithm>

#include "spline/basis.hpp"

namespace meshspline::analysis {
namespace {

using Eigen::Vector3d;

struct LineBasis {
  int span = 0;
  int order = 0;  // derivatives 0..order are written, the higher ones vanish
  spline::BasisDerivatives ders;
};

LineBasis line_basis(const std::vector<double>& knots, int degree, double t, int order) {
  LineBasis basis;
  basis.span = spline::find_span(knots, degree, t);
  basis.order = std::min(order, degree);
  basis.ders = spline::basis_function_derivatives(knots, degree, basis.span, t, basis.order);
  return basis;
}

// The partial d^(k+l) S / du^k dv^l among the six of GridPartials.
constexpr int partial_index(int k, int l) {
  return (k + l) * (k + l + 1) / 2 + l;
}

}  // namespace

void grid_partials(const BSplineSurface& s, std::span<const double> us, std::span<const double> vs,
                   int order, const GridPartials& out) {
  const int pu = s.degree_u(), pv = s.degree_v();
  std::vector<LineBasis> v_basis;
  v_basis.reserve(vs.size());
  for (const double v : vs) v_basis.push_back(line_basis(s.knots_v(), pv, v, order));
  // column[j * (order + 1) + k]: the k-th u-derivative of the curve of control column j at u.
  const std::size_t stride = static_cast<std::size_t>(order) + 1;
  std::vector<Vector3d> column(static_cast<std::size_t>(s.count_v()) * stride);
  for (std::size_t i = 0; i < us.size(); ++i) {
    const LineBasis u = line_basis(s.knots_u(), pu, us[i], order);
    for (int j = 0; j < s.count_v(); ++j) {
      for (int k = 0; k <= order; ++k) {
        Vector3d sum = Vector3d::Zero();
        if (k <= u.order) {
          for (int r = 0; r <= pu; ++r) sum += u.ders[k][r] * s.control_point(u.span - pu + r, j);
        }
        column[j * stride + k] = sum;
      }
    }
    for (std::size_t j = 0; j < vs.size(); ++j) {
      const LineBasis& v = v_basis[j];
      const std::size_t at = i * vs.size() + j;
      for (int k = 0; k <= order; ++k) {
        for (int l = 0; k + l <= order; ++l) {
          Vector3d sum = Vector3d::Zero();
          if (l <= v.order) {
            for (int r = 0; r <= pv; ++r)
              sum += v.ders[l][r] * column[(v.span - pv + r) * stride + k];
          }
          out[partial_index(k, l)][at] = sum;
        }
      }
    }
  }
}

std::vector<SurfaceJet> grid_jets(const BSplineSurface& s, std::span<const double> us,
                                  std::span<const double> vs) {
  const std::size_t n = us.size() * vs.size();
  std::array<std::vector<Vector3d>, 6> partials;
  GridPartials out;
  for (int p = 0; p < 6; ++p) {
    partials[p].resize(n);
    out[p] = partials[p].data();
  }
  grid_partials(s, us, vs, 2, out);
  std::vector<SurfaceJet> jets(n);
  for (std::size_t b = 0; b < us.size(); ++b) {
    for (std::size_t a = 0; a < vs.size(); ++a) {
      const std::size_t at = b * vs.size() + a;
      jets[a * us.size() + b] = {partials[0][at], partials[1][at], partials[2][at],
                                 partials[3][at], partials[4][at], partials[5][at]};
    }
  }
  return jets;
}

}  // namespace meshspline::analysis
