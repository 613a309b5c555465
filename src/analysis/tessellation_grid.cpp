#include "analysis/tessellation_grid.hpp"

#include <algorithm>
#include <cmath>

namespace meshspline::analysis {
namespace {

// A partial derivative of the surface as a B-spline surface; the surface's knot span k (in u)
// is span k - shift_u of the derivative, so on it the derivative's control points i in
// [k - shift_u - degree_u, k - shift_u] are the ones that count (likewise in v).
struct DerivativeNet {
  BSplineSurface surface;
  int shift_u = 0;
  int shift_v = 0;
};

DerivativeNet transposed(const DerivativeNet& net) {
  const BSplineSurface& s = net.surface;
  std::vector<Eigen::Vector3d> points;
  for (int j = 0; j < s.count_v(); ++j) {
    for (int i = 0; i < s.count_u(); ++i) points.push_back(s.control_point(i, j));
  }
  return {BSplineSurface(s.degree_v(), s.degree_u(), s.knots_v(), s.knots_u(), s.count_v(),
                         s.count_u(), points),
          net.shift_v, net.shift_u};
}

// d/du: Q_i = p (P_(i+1) - P_i) / (t_(i+p+1) - t_(i+1)) on t_1 .. t_(m-1) (The NURBS Book eq.
// 3.8), zero where the knot difference vanishes (so does the basis function it multiplies).
// Degree 0 gives the zero surface of the same shape.
DerivativeNet derivative_u(const DerivativeNet& net) {
  const BSplineSurface& s = net.surface;
  const int p = s.degree_u();
  if (p == 0) {
    return {BSplineSurface(
                0, s.degree_v(), s.knots_u(), s.knots_v(), s.count_u(), s.count_v(),
                std::vector<Eigen::Vector3d>(s.control_points().size(), Eigen::Vector3d::Zero())),
            net.shift_u, net.shift_v};
  }
  const std::vector<double>& t = s.knots_u();
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i + 1 < s.count_u(); ++i) {
    const double span = t[static_cast<std::size_t>(i + p + 1)] - t[static_cast<std::size_t>(i + 1)];
    const double factor = span > 0 ? p / span : 0.0;
    for (int j = 0; j < s.count_v(); ++j) {
      points.push_back(factor * (s.control_point(i + 1, j) - s.control_point(i, j)));
    }
  }
  return {BSplineSurface(p - 1, s.degree_v(), std::vector<double>(t.begin() + 1, t.end() - 1),
                         s.knots_v(), s.count_u() - 1, s.count_v(), points),
          net.shift_u + 1, net.shift_v};
}

DerivativeNet derivative_v(const DerivativeNet& net) {
  return transposed(derivative_u(transposed(net)));
}

// Largest |control point| of the derivative over the surface's knot span (k, l).
double bound_on_span(const DerivativeNet& net, int k, int l) {
  const BSplineSurface& s = net.surface;
  const int i_first = std::max(k - net.shift_u - s.degree_u(), 0);
  const int i_last = std::min(k - net.shift_u, s.count_u() - 1);
  const int j_first = std::max(l - net.shift_v - s.degree_v(), 0);
  const int j_last = std::min(l - net.shift_v, s.count_v() - 1);
  double bound = 0;
  for (int i = i_first; i <= i_last; ++i) {
    for (int j = j_first; j <= j_last; ++j) bound = std::max(bound, s.control_point(i, j).norm());
  }
  return bound;
}

// Indices k of the non-empty knot spans [knots[k], knots[k + 1]] of the domain.
std::vector<int> spans(const std::vector<double>& knots, int degree, int count) {
  std::vector<int> result;
  for (int k = degree; k < count; ++k) {
    if (knots[static_cast<std::size_t>(k)] < knots[static_cast<std::size_t>(k + 1)]) {
      result.push_back(k);
    }
  }
  return result;
}

// The parameters: each span cut into its number of equal segments, ends hit exactly.
std::vector<double> parameters(const std::vector<double>& knots, const std::vector<int>& spans,
                               const std::vector<double>& segments) {
  std::vector<double> result;
  for (std::size_t s = 0; s < spans.size(); ++s) {
    const double start = knots[static_cast<std::size_t>(spans[s])];
    const double end = knots[static_cast<std::size_t>(spans[s] + 1)];
    const int n = static_cast<int>(segments[s]);
    for (int i = 0; i < n; ++i) result.push_back(start + (end - start) * i / n);
  }
  result.push_back(knots[static_cast<std::size_t>(spans.back() + 1)]);
  return result;
}

}  // namespace

TessellationGrid tessellation_grid(const BSplineSurface& surface, double tolerance,
                                   int max_segments_per_span) {
  const DerivativeNet su = derivative_u({surface});
  const DerivativeNet suu = derivative_u(su);
  const DerivativeNet suv = derivative_v(su);
  const DerivativeNet svv = derivative_v(derivative_v({surface}));
  const std::vector<int> spans_u = spans(surface.knots_u(), surface.degree_u(), surface.count_u());
  const std::vector<int> spans_v = spans(surface.knots_v(), surface.degree_v(), surface.count_v());
  auto length = [](const std::vector<double>& knots, int k) {
    return knots[static_cast<std::size_t>(k + 1)] - knots[static_cast<std::size_t>(k)];
  };

  // Real-valued counts first (they may be huge on a spiked patch), each term <= tolerance / 2.
  std::vector<double> n_u(spans_u.size(), 1.0), n_v(spans_v.size(), 1.0);
  for (std::size_t a = 0; a < spans_u.size(); ++a) {
    for (std::size_t b = 0; b < spans_v.size(); ++b) {
      const int k = spans_u[a], l = spans_v[b];
      const double half = tolerance / 2;
      n_u[a] = std::max(n_u[a], std::ceil(length(surface.knots_u(), k) *
                                          std::sqrt(bound_on_span(suu, k, l) / half)));
      n_v[b] = std::max(n_v[b], std::ceil(length(surface.knots_v(), l) *
                                          std::sqrt(bound_on_span(svv, k, l) / half)));
    }
  }
  // The mixed term: refining both directions by f divides du dv by f^2; refining only adds.
  for (std::size_t a = 0; a < spans_u.size(); ++a) {
    for (std::size_t b = 0; b < spans_v.size(); ++b) {
      const int k = spans_u[a], l = spans_v[b];
      const double du = length(surface.knots_u(), k) / n_u[a];
      const double dv = length(surface.knots_v(), l) / n_v[b];
      const double mixed = bound_on_span(suv, k, l) * du * dv;
      if (mixed > tolerance / 2) {
        const double f = std::sqrt(mixed / (tolerance / 2));
        n_u[a] = std::ceil(n_u[a] * f);
        n_v[b] = std::ceil(n_v[b] * f);
      }
    }
  }

  TessellationGrid grid;
  const double cap = max_segments_per_span;
  for (std::vector<double>* counts : {&n_u, &n_v}) {
    for (double& n : *counts) {
      if (!(n <= cap)) {  // also a NaN or infinite count
        grid.capped = true;
        n = cap;
      }
    }
  }
  grid.u = parameters(surface.knots_u(), spans_u, n_u);
  grid.v = parameters(surface.knots_v(), spans_v, n_v);
  grid.points.reserve(grid.u.size() * grid.v.size());
  for (double u : grid.u) {
    for (double v : grid.v) grid.points.push_back(surface.evaluate(u, v));
  }
  return grid;
}

}  // namespace meshspline::analysis
