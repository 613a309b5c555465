#include "spline/piecewise_bezier.hpp"

#include <algorithm>
#include <array>
#include <iterator>
#include <sstream>

#include "meshspline/error.hpp"
#include "spline/basis.hpp"
#include "spline/binomial.hpp"
#include "spline/knot_insertion.hpp"
#include "spline/recent_spaces_cache.hpp"

namespace meshspline::spline {
namespace {

// The blossom of the Bezier piece `points` (degree rows - 1) on [a, b] at the arguments u_1..u_p
// (de Casteljau's algorithm with u_r at step r); `work` is scratch of the same shape.
template <class Points, class Arguments>
Eigen::RowVectorXd bezier_blossom(const Points& points, double a, double b,
                                  const Arguments& arguments, Eigen::MatrixXd& work) {
  work = points;
  const int p = static_cast<int>(points.rows()) - 1;
  for (int r = 1; r <= p; ++r) {
    const double s = (arguments[static_cast<std::size_t>(r - 1)] - a) / (b - a);
    for (int i = 0; i <= p - r; ++i) work.row(i) = (1.0 - s) * work.row(i) + s * work.row(i + 1);
  }
  return work.row(0);
}

// The blossom of a B-spline on its span J (t_J < t_(J+1)) at u_1..u_p (de Boor's algorithm
// with u_r at step r).
Eigen::RowVectorXd spline_blossom(const CoefficientSpline& spline, int span,
                                  const std::vector<double>& arguments, Eigen::MatrixXd& work) {
  const int p = spline.degree;
  const std::vector<double>& t = spline.knots;
  work = spline.coefficients.middleRows(span - p, p + 1);
  for (int r = 1; r <= p; ++r) {
    for (int i = span; i >= span - p + r; --i) {
      const double alpha = (arguments[static_cast<std::size_t>(r - 1)] - t[i]) /
                           (t[static_cast<std::size_t>(i + p + 1 - r)] - t[i]);
      const int row = i - (span - p);
      work.row(row) = (1.0 - alpha) * work.row(row - 1) + alpha * work.row(row);
    }
  }
  return work.row(p);
}

int piece_containing(const std::vector<double>& breaks, double t) {
  const auto after = std::upper_bound(breaks.begin(), breaks.end(), t);
  const int j = static_cast<int>(std::distance(breaks.begin(), after)) - 1;
  return std::clamp(j, 0, static_cast<int>(breaks.size()) - 2);
}

int combined_smoothness(int a, int b) {
  return std::min(a, b);
}

// The breaks of a spline space (the knot values of its domain) and the smoothness there.
PiecewiseBezier space_breaks(int degree, const std::vector<double>& knots) {
  const int count = static_cast<int>(knots.size()) - degree - 1;
  PiecewiseBezier result;
  result.degree = degree;
  result.breaks.push_back(knots[static_cast<std::size_t>(degree)]);
  for (int span = degree; span < count; ++span) {
    if (!(knots[span] < knots[span + 1])) continue;
    if (result.breaks.size() > 1)
      result.smoothness.push_back(degree - multiplicity(knots, knots[span]));
    result.breaks.push_back(knots[span + 1]);
  }
  return result;
}

// Bezier extraction: the matrix taking the coefficients of the space (degree, knots) to the
// Bezier points of its pieces, from the blossoms of the basis functions.
struct BezierExtraction {
  Eigen::MatrixXd matrix;
};

BezierExtraction bezier_extraction(int degree, const std::vector<double>& knots) {
  const int p = degree;
  const int count = static_cast<int>(knots.size()) - p - 1;
  const CoefficientSpline basis{p, knots, Eigen::MatrixXd::Identity(count, count)};
  const PiecewiseBezier breaks = space_breaks(p, knots);
  Eigen::MatrixXd extraction(static_cast<Eigen::Index>(breaks.piece_count()) * (p + 1), count);
  Eigen::MatrixXd work;
  std::vector<double> arguments(static_cast<std::size_t>(p));
  int j = 0;
  for (int span = p; span < count; ++span) {
    if (!(knots[span] < knots[span + 1])) continue;
    const double a = knots[span], b = knots[span + 1];
    for (int k = 0; k <= p; ++k) {
      std::fill(arguments.begin(), arguments.end() - k, a);
      std::fill(arguments.end() - k, arguments.end(), b);
      extraction.row(j * (p + 1) + k) = spline_blossom(basis, span, arguments, work);
    }
    ++j;
  }
  return {extraction};
}

Eigen::MatrixXd blossoms_in_space(const PiecewiseBezier& spline, int degree,
                                  const std::vector<double>& knots) {
  const int p = degree;
  const int count = static_cast<int>(knots.size()) - p - 1;
  Eigen::MatrixXd coefficients(count, spline.points.cols());
  Eigen::MatrixXd work;
  for (int i = 0; i < count; ++i) {
    const auto arguments = knots.begin() + i + 1;
    double site = 0.0;
    for (int r = 0; r < p; ++r) site += arguments[r];
    site = p > 0 ? std::clamp(site / p, knots[i + 1], knots[i + p]) : knots[i];
    // The piece containing the Greville site overlaps the support of N_i, and extrapolates least.
    int j = piece_containing(spline.breaks, site);
    if (j > 0 && site == spline.breaks[j] && !(knots[i + p + 1] > site)) --j;
    coefficients.row(i) =
        bezier_blossom(spline.piece(j), spline.breaks[j], spline.breaks[j + 1], arguments, work);
  }
  return coefficients;
}

// The inverse map for pieces on the space's own breaks, from the blossoms of the Bernstein
// polynomials of each piece (see coefficients_in_space).
struct BlossomMatrix {
  Eigen::MatrixXd matrix;
};

BlossomMatrix blossom_matrix(int degree, const std::vector<double>& knots) {
  PiecewiseBezier unit = space_breaks(degree, knots);
  const Eigen::Index size = static_cast<Eigen::Index>(unit.piece_count()) * (degree + 1);
  unit.points = Eigen::MatrixXd::Identity(size, size);
  return {blossoms_in_space(unit, degree, knots)};
}

}  // namespace

PiecewiseBezier to_piecewise_bezier(const CoefficientSpline& spline) {
  PiecewiseBezier result = space_breaks(spline.degree, spline.knots);
  const BezierExtraction& extraction = recent_spaces_lookup<BezierExtraction>(
      spline.degree, spline.knots, 0,
      [&] { return bezier_extraction(spline.degree, spline.knots); });
  result.points = extraction.matrix * spline.coefficients;
  return result;
}

Eigen::MatrixXd coefficients_in_space(const PiecewiseBezier& spline, int degree,
                                      const std::vector<double>& knots) {
  if (spline.breaks != space_breaks(degree, knots).breaks) {
    return blossoms_in_space(spline, degree, knots);
  }
  const BlossomMatrix& blossoms = recent_spaces_lookup<BlossomMatrix>(
      degree, knots, 0, [&] { return blossom_matrix(degree, knots); });
  return blossoms.matrix * spline.points;
}

std::vector<double> bspline_knots(const PiecewiseBezier& spline) {
  const int p = spline.degree;
  std::vector<double> knots(static_cast<std::size_t>(p) + 1, spline.breaks.front());
  for (int j = 1; j < spline.piece_count(); ++j) {
    const int smoothness = spline.smoothness[j - 1];
    if (smoothness < p) {
      knots.insert(knots.end(), static_cast<std::size_t>(p - std::max(smoothness, -1)),
                   spline.breaks[j]);
    }
  }
  knots.insert(knots.end(), static_cast<std::size_t>(p) + 1, spline.breaks.back());
  return knots;
}

CoefficientSpline to_coefficient_spline(const PiecewiseBezier& spline) {
  std::vector<double> knots = bspline_knots(spline);
  Eigen::MatrixXd coefficients = coefficients_in_space(spline, spline.degree, knots);
  return CoefficientSpline{spline.degree, std::move(knots), std::move(coefficients)};
}

std::vector<double> merged_breaks(const PiecewiseBezier& a, const PiecewiseBezier& b) {
  if (a.breaks.front() != b.breaks.front() || a.breaks.back() != b.breaks.back()) {
    std::ostringstream message;
    message.precision(17);
    message << "piecewise Bezier: domains differ, [" << a.breaks.front() << ", " << a.breaks.back()
            << "] and [" << b.breaks.front() << ", " << b.breaks.back() << "]";
    throw InputError(message.str());
  }
  std::vector<double> merged;
  std::set_union(a.breaks.begin(), a.breaks.end(), b.breaks.begin(), b.breaks.end(),
                 std::back_inserter(merged));
  return merged;
}

PiecewiseBezier refined(const PiecewiseBezier& spline, const std::vector<double>& breaks) {
  if (breaks == spline.breaks) return spline;
  const int p = spline.degree;
  PiecewiseBezier result;
  result.degree = p;
  result.breaks = breaks;
  result.points.resize(static_cast<Eigen::Index>(breaks.size() - 1) * (p + 1),
                       spline.points.cols());
  Eigen::MatrixXd work;
  std::vector<double> arguments(static_cast<std::size_t>(p));
  for (int j = 0; j + 1 < static_cast<int>(breaks.size()); ++j) {
    const double c = breaks[j], d = breaks[j + 1];
    const int old = piece_containing(spline.breaks, 0.5 * (c + d));
    if (j > 0) {
      const auto at = std::lower_bound(spline.breaks.begin(), spline.breaks.end(), c);
      const bool old_break = at != spline.breaks.end() && *at == c;
      result.smoothness.push_back(
          old_break ? spline.smoothness[std::distance(spline.breaks.begin(), at) - 1]
                    : kSmoothBreak);
    }
    if (spline.breaks[old] == c && spline.breaks[old + 1] == d) {
      result.piece(j) = spline.piece(old);
      continue;
    }
    for (int k = 0; k <= p; ++k) {
      std::fill(arguments.begin(), arguments.end() - k, c);
      std::fill(arguments.end() - k, arguments.end(), d);
      result.points.row(j * (p + 1) + k) = bezier_blossom(spline.piece(old), spline.breaks[old],
                                                          spline.breaks[old + 1], arguments, work);
    }
  }
  return result;
}

// Farin Sec. 5.1 (NURBS Book eq. 5.36): Q_k = sum_i C(p, i) C(t, k - i) / C(p + t, k) P_i.
PiecewiseBezier elevated(const PiecewiseBezier& spline, int degree) {
  const int p = spline.degree;
  if (degree == p) return spline;
  const int times = degree - p;
  PiecewiseBezier result{degree, spline.breaks, spline.smoothness, {}};
  result.points.setZero(static_cast<Eigen::Index>(spline.piece_count()) * (degree + 1),
                        spline.points.cols());
  const Eigen::Index dimension = spline.points.cols();
  for (int j = 0; j < spline.piece_count(); ++j) {
    const Eigen::Index from = static_cast<Eigen::Index>(j) * (p + 1);
    const Eigen::Index to = static_cast<Eigen::Index>(j) * (degree + 1);
    for (int k = 0; k <= degree; ++k) {
      for (int i = std::max(0, k - times); i <= std::min(p, k); ++i) {
        const double weight = binomial(p, i) * binomial(times, k - i) / binomial(degree, k);
        for (Eigen::Index c = 0; c < dimension; ++c) {
          result.points(to + k, c) += weight * spline.points(from + i, c);
        }
      }
    }
  }
  return result;
}

// Farin Sec. 6.9: the product of Bernstein polynomials of degrees a and b has the Bezier points
// h_k = sum_(i + j = k) C(a, i) C(b, j) / C(a + b, k) f_i g_j.
PiecewiseBezier product(const PiecewiseBezier& f, const PiecewiseBezier& g) {
  const std::vector<double> breaks = merged_breaks(f, g);
  const PiecewiseBezier a = refined(f, breaks);
  const PiecewiseBezier b = refined(g, breaks);
  const int degree = a.degree + b.degree;
  PiecewiseBezier result{degree, breaks, {}, {}};
  for (std::size_t j = 0; j < a.smoothness.size(); ++j) {
    result.smoothness.push_back(combined_smoothness(a.smoothness[j], b.smoothness[j]));
  }
  result.points.setZero(static_cast<Eigen::Index>(result.piece_count()) * (degree + 1),
                        b.points.cols());
  const Eigen::Index dimension = b.points.cols();
  for (int j = 0; j < result.piece_count(); ++j) {
    const Eigen::Index fa = static_cast<Eigen::Index>(j) * (a.degree + 1);
    const Eigen::Index gb = static_cast<Eigen::Index>(j) * (b.degree + 1);
    const Eigen::Index h = static_cast<Eigen::Index>(j) * (degree + 1);
    for (int i = 0; i <= a.degree; ++i) {
      for (int l = 0; l <= b.degree; ++l) {
        const double weight = binomial(a.degree, i) * binomial(b.degree, l) /
                              binomial(degree, i + l) * a.points(fa + i, 0);
        for (Eigen::Index c = 0; c < dimension; ++c) {
          result.points(h + i + l, c) += weight * b.points(gb + l, c);
        }
      }
    }
  }
  return result;
}

}  // namespace meshspline::spline
