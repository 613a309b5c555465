#include "analysis/tessellation_grid.hpp"

#include <algorithm>
#include <cmath>

namespace meshspline::analysis {
namespace {

// Control net of a partial derivative of the surface; the surface's knot span k (in u) is span
// k - shift_u of the net, so on it the net's points i in [k - shift_u - degree_u, k - shift_u]
// are the ones that count (likewise in v).
struct DerivativeNet {
  std::vector<Eigen::Vector3d> points;  // points[i * count_v + j]
  int count_u = 0;
  int count_v = 0;
  int degree_u = 0;
  int degree_v = 0;
  std::vector<double> knots_u;
  std::vector<double> knots_v;
  int shift_u = 0;
  int shift_v = 0;
};

DerivativeNet net_of(const BSplineSurface& surface) {
  return {surface.control_points(), surface.count_u(), surface.count_v(), surface.degree_u(),
          surface.degree_v(),       surface.knots_u(), surface.knots_v()};
}

DerivativeNet transposed(const DerivativeNet& net) {
  DerivativeNet t{{},          net.count_v, net.count_u, net.degree_v, net.degree_u,
                  net.knots_v, net.knots_u, net.shift_v, net.shift_u};
  t.points.resize(net.points.size());
  for (int i = 0; i < net.count_u; ++i) {
    for (int j = 0; j < net.count_v; ++j) {
      t.points[static_cast<std::size_t>(j * net.count_u + i)] =
          net.points[static_cast<std::size_t>(i * net.count_v + j)];
    }
  }
  return t;
}

// d/du: Q_i = p (P_(i+1) - P_i) / (t_(i+p+1) - t_(i+1)) on t_1 .. t_(m-1) (The NURBS Book eq.
// 3.8), zero where the knot difference vanishes (so does the basis function it multiplies).
// Degree 0 gives the zero net of the same shape.
DerivativeNet derivative_u(const DerivativeNet& net) {
  const int p = net.degree_u;
  if (p == 0) {
    DerivativeNet zero = net;
    std::fill(zero.points.begin(), zero.points.end(), Eigen::Vector3d::Zero());
    return zero;
  }
  DerivativeNet d{{},           net.count_u - 1,
                  net.count_v,  p - 1,
                  net.degree_v, std::vector<double>(net.knots_u.begin() + 1, net.knots_u.end() - 1),
                  net.knots_v,  net.shift_u + 1,
                  net.shift_v};
  d.points.resize(static_cast<std::size_t>(d.count_u * d.count_v));
  for (int i = 0; i < d.count_u; ++i) {
    const double span = net.knots_u[static_cast<std::size_t>(i + p + 1)] -
                        net.knots_u[static_cast<std::size_t>(i + 1)];
    const double factor = span > 0 ? p / span : 0.0;
    for (int j = 0; j < d.count_v; ++j) {
      d.points[static_cast<std::size_t>(i * d.count_v + j)] =
          factor * (net.points[static_cast<std::size_t>((i + 1) * net.count_v + j)] -
                    net.points[static_cast<std::size_t>(i * net.count_v + j)]);
    }
  }
  return d;
}

DerivativeNet derivative_v(const DerivativeNet& net) {
  return transposed(derivative_u(transposed(net)));
}

// Largest |point| of the net over the surface's knot span (k, l).
double bound_on_span(const DerivativeNet& net, int k, int l) {
  const int i_first = std::max(k - net.shift_u - net.degree_u, 0);
  const int i_last = std::min(k - net.shift_u, net.count_u - 1);
  const int j_first = std::max(l - net.shift_v - net.degree_v, 0);
  const int j_last = std::min(l - net.shift_v, net.count_v - 1);
  double bound = 0;
  for (int i = i_first; i <= i_last; ++i) {
    for (int j = j_first; j <= j_last; ++j) {
      bound = std::max(bound, net.points[static_cast<std::size_t>(i * net.count_v + j)].norm());
    }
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
  const DerivativeNet su = derivative_u(net_of(surface));
  const DerivativeNet suu = derivative_u(su);
  const DerivativeNet suv = derivative_v(su);
  const DerivativeNet svv = derivative_v(derivative_v(net_of(surface)));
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
