#include "analysis/grid_jets.hpp"

#include <algorithm>
#include <array>

#include "spline/basis.hpp"

namespace meshspline::analysis {
namespace {

using Eigen::Vector3d;

struct LineBasis {
  int span = 0;
  int order = 0;  // derivatives 0..order are written, the higher ones vanish
  spline::BasisDerivatives ders;
};

LineBasis line_basis(const std::vector<double>& knots, int degree, double t) {
  LineBasis basis;
  basis.span = spline::find_span(knots, degree, t);
  basis.order = std::min(2, degree);
  basis.ders = spline::basis_function_derivatives(knots, degree, basis.span, t, basis.order);
  return basis;
}

}  // namespace

std::vector<SurfaceJet> grid_jets(const BSplineSurface& s, std::span<const double> us,
                                  std::span<const double> vs) {
  const int pu = s.degree_u(), pv = s.degree_v();
  std::vector<LineBasis> v_basis;
  for (const double v : vs) v_basis.push_back(line_basis(s.knots_v(), pv, v));
  std::vector<SurfaceJet> jets(us.size() * vs.size());
  // column[j][k]: the k-th u-derivative of the curve of control column j at u.
  std::vector<std::array<Vector3d, 3>> column(static_cast<std::size_t>(s.count_v()));
  for (std::size_t b = 0; b < us.size(); ++b) {
    const LineBasis u = line_basis(s.knots_u(), pu, us[b]);
    for (int j = 0; j < s.count_v(); ++j) {
      for (int k = 0; k < 3; ++k) {
        Vector3d sum = Vector3d::Zero();
        if (k <= u.order) {
          for (int r = 0; r <= pu; ++r) sum += u.ders[k][r] * s.control_point(u.span - pu + r, j);
        }
        column[j][k] = sum;
      }
    }
    for (std::size_t a = 0; a < vs.size(); ++a) {
      const LineBasis& v = v_basis[a];
      const auto partial = [&](int k, int l) {
        Vector3d sum = Vector3d::Zero();
        if (l > v.order) return sum;
        for (int r = 0; r <= pv; ++r) sum += v.ders[l][r] * column[v.span - pv + r][k];
        return sum;
      };
      jets[a * us.size() + b] = {partial(0, 0), partial(1, 0), partial(0, 1),
                                 partial(2, 0), partial(1, 1), partial(0, 2)};
    }
  }
  return jets;
}

}  // namespace meshspline::analysis
