#include "spline/knot_insertion.hpp"

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "meshspline/error.hpp"
#include "spline/basis.hpp"

namespace meshspline::spline {

namespace {

void validate_new_knots(const CoefficientSpline& spline, std::span<const double> new_knots) {
  const double start = spline.domain_start();
  const double end = spline.domain_end();
  const auto fail = [](std::size_t j, double x, const std::string& problem) {
    std::ostringstream message;
    message.precision(17);
    message << "knot refinement: new knot " << j << " (" << x << ") " << problem;
    throw InputError(message.str());
  };
  for (std::size_t j = 0; j < new_knots.size(); ++j) {
    const double x = new_knots[j];
    if (!(x >= start && x <= end)) {
      std::ostringstream domain;
      domain.precision(17);
      domain << "is outside the domain [" << start << ", " << end << "]";
      fail(j, x, domain.str());
    }
    if (j > 0 && x < new_knots[j - 1]) {
      fail(j, x, "is less than new knot " + std::to_string(j - 1) + "; new knots must be sorted");
    }
  }
  for (std::size_t j = 0; j < new_knots.size(); ++j) {
    const double x = new_knots[j];
    const int repeats = multiplicity(new_knots, x) + multiplicity(spline.knots, x);
    if (repeats > spline.degree + 1) {
      fail(j, x,
           "would be repeated " + std::to_string(repeats) +
               " times, more than degree + 1 = " + std::to_string(spline.degree + 1));
    }
  }
}

}  // namespace

int multiplicity(std::span<const double> knots, double value) {
  const auto range = std::equal_range(knots.begin(), knots.end(), value);
  return static_cast<int>(range.second - range.first);
}

// The NURBS Book A5.4 (RefineKnotVectCurve), on coefficient rows.
CoefficientSpline refine_knots(const CoefficientSpline& spline, std::span<const double> new_knots) {
  validate_new_knots(spline, new_knots);
  if (new_knots.empty()) return spline;
  const int p = spline.degree;
  const int n = spline.count() - 1;
  const int m = n + p + 1;
  const int r = static_cast<int>(new_knots.size()) - 1;
  const std::vector<double>& U = spline.knots;
  const Eigen::MatrixXd& P = spline.coefficients;
  const auto X = [&](int j) { return new_knots[static_cast<std::size_t>(j)]; };

  const int a = find_span(U, p, X(0));
  const int b = find_span(U, p, X(r)) + 1;
  CoefficientSpline refined{p, std::vector<double>(static_cast<std::size_t>(m + r + 2)),
                            Eigen::MatrixXd(n + r + 2, P.cols())};
  std::vector<double>& Ubar = refined.knots;
  Eigen::MatrixXd& Q = refined.coefficients;
  for (int j = 0; j <= a - p; ++j) Q.row(j) = P.row(j);
  for (int j = b - 1; j <= n; ++j) Q.row(j + r + 1) = P.row(j);
  for (int j = 0; j <= a; ++j) Ubar[j] = U[j];
  for (int j = b + p; j <= m; ++j) Ubar[j + r + 1] = U[j];
  int i = b + p - 1;
  int k = b + p + r;
  for (int j = r; j >= 0; --j) {
    while (X(j) <= U[i] && i > a) {
      Q.row(k - p - 1) = P.row(i - p - 1);
      Ubar[k] = U[i];
      --k;
      --i;
    }
    Q.row(k - p - 1) = Q.row(k - p);
    for (int l = 1; l <= p; ++l) {
      const int ind = k - p + l;
      const double numerator = Ubar[k + l] - X(j);
      if (numerator == 0.0) {
        Q.row(ind - 1) = Q.row(ind);
      } else {
        const double alpha = numerator / (Ubar[k + l] - U[i - p + l]);
        Q.row(ind - 1) = alpha * Q.row(ind - 1) + (1.0 - alpha) * Q.row(ind);
      }
    }
    Ubar[k] = X(j);
    --k;
  }
  return refined;
}

CoefficientSpline clamped(const CoefficientSpline& spline) {
  const int p = spline.degree;
  const double start = spline.domain_start();
  const double end = spline.domain_end();
  const int missing_start = p + 1 - multiplicity(spline.knots, start);
  const int missing_end = p + 1 - multiplicity(spline.knots, end);
  if (missing_start == 0 && missing_end == 0 && spline.knots.front() == start &&
      spline.knots.back() == end) {
    return spline;
  }
  std::vector<double> new_knots(static_cast<std::size_t>(missing_start), start);
  new_knots.insert(new_knots.end(), static_cast<std::size_t>(missing_end), end);
  const CoefficientSpline refined = refine_knots(spline, new_knots);
  // Basis functions supported outside [start, end] vanish on the domain: drop them.
  const auto first = std::lower_bound(refined.knots.begin(), refined.knots.end(), start);
  const auto last = std::upper_bound(refined.knots.begin(), refined.knots.end(), end);
  const int drop_front = static_cast<int>(first - refined.knots.begin());
  const int drop_back = static_cast<int>(refined.knots.end() - last);
  CoefficientSpline result{p, std::vector<double>(first, last), {}};
  result.coefficients =
      refined.coefficients.middleRows(drop_front, refined.count() - drop_front - drop_back);
  return result;
}

template <int Dim>
BSplineCurve<Dim> refine_knots(const BSplineCurve<Dim>& curve, std::span<const double> new_knots) {
  return to_curve<Dim>(refine_knots(to_coefficient_spline(curve), new_knots));
}

template <int Dim>
BSplineCurve<Dim> insert_knot(const BSplineCurve<Dim>& curve, double t, int times) {
  if (times < 0) {
    throw InputError("knot insertion: count " + std::to_string(times) + " is negative");
  }
  const std::vector<double> new_knots(static_cast<std::size_t>(times), t);
  return refine_knots(curve, new_knots);
}

template <int Dim>
BSplineCurve<Dim> clamped(const BSplineCurve<Dim>& curve) {
  return to_curve<Dim>(clamped(to_coefficient_spline(curve)));
}

#define MESHSPLINE_INSTANTIATE(Dim)                                                           \
  template BSplineCurve<Dim> refine_knots(const BSplineCurve<Dim>&, std::span<const double>); \
  template BSplineCurve<Dim> insert_knot(const BSplineCurve<Dim>&, double, int);              \
  template BSplineCurve<Dim> clamped(const BSplineCurve<Dim>&);
MESHSPLINE_INSTANTIATE(1)
MESHSPLINE_INSTANTIATE(2)
MESHSPLINE_INSTANTIATE(3)
#undef MESHSPLINE_INSTANTIATE

}  // namespace meshspline::spline
