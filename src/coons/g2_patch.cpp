#include "coons/g2_patch.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "coons/hermite_spline.hpp"
#include "spline/basis.hpp"
#include "spline/binomial.hpp"
#include "spline/hermite.hpp"
#include "spline/knot_insertion.hpp"
#include "spline/piecewise_bezier.hpp"

namespace meshspline::coons {
namespace {

using Eigen::Matrix;

// Every curve has the pieces [0, 1/3], [1/3, 2/3], [2/3, 1] (hermite_spline_knots).
constexpr int kPieces = 3;

const std::vector<double>& piece_breaks() {
  static const std::vector<double> breaks = [] {
    const std::vector<double> knots = hermite_spline_knots(2);
    return std::vector<double>{0.0, knots[4], knots[5], 1.0};
  }();
  return breaks;
}

double piece_length(int j) {
  return piece_breaks()[j + 1] - piece_breaks()[j];
}

// The Bezier points of the three pieces of a polynomial spline of degree P: row j (P + 1) + k
// is point k of piece j.
template <int P, int Cols>
struct Pieces {
  Matrix<double, kPieces*(P + 1), Cols> points;
};

// The tables below are fixed-size copies of matrices computed at run time.
void require_size(const Eigen::MatrixXd& matrix, int rows, int cols, const char* table) {
  if (matrix.rows() != rows || matrix.cols() != cols) {
    throw std::logic_error(std::string("g2_patch: table ") + table + " is " +
                           std::to_string(matrix.rows()) + " x " + std::to_string(matrix.cols()) +
                           ", expected " + std::to_string(rows) + " x " + std::to_string(cols));
  }
}

// A fixed linear map kept as its nonzero entries (most maps here are sparse: blossoms in a
// space of the same breaks, degree elevation, end derivatives), applied without allocation.
template <int Rows, int Cols>
class LinearMap {
 public:
  explicit LinearMap(const Eigen::MatrixXd& matrix) {
    require_size(matrix, Rows, Cols, "of a linear map");
    for (int i = 0; i < Rows; ++i) {
      for (int j = 0; j < Cols; ++j) {
        if (matrix(i, j) != 0.0) entries_.push_back({i, j, matrix(i, j)});
      }
    }
  }

  template <int Dim>
  Matrix<double, Rows, Dim> operator()(const Matrix<double, Cols, Dim>& in) const {
    Matrix<double, Rows, Dim> out = Matrix<double, Rows, Dim>::Zero();
    for (const Entry& e : entries_) out.row(e.row) += e.weight * in.row(e.col);
    return out;
  }

 private:
  struct Entry {
    int row;
    int col;
    double weight;
  };
  std::vector<Entry> entries_;
};

// The Bezier extraction of the Hermite spline space of order m, whose pieces must be those
// of every other table here.
Eigen::MatrixXd hermite_spline_extraction(int m) {
  const spline::PiecewiseBezier pieces = spline::to_piecewise_bezier(spline::CoefficientSpline{
      2 * m - 1, hermite_spline_knots(m), Eigen::MatrixXd::Identity(2 * m + 2, 2 * m + 2)});
  if (pieces.breaks != piece_breaks()) {
    throw std::logic_error("g2_patch: the Hermite spline of order " + std::to_string(m) +
                           " has other pieces than [0, 1/3], [1/3, 2/3], [2/3, 1]");
  }
  return pieces.points;
}

// The Bezier points of the Hermite spline of order M from its end jets (rows 0..M: the
// derivatives at t = 0, then at t = 1): its control points (hermite_spline_inverse), then their
// Bezier extraction. The two maps multiplied into one round worse (docs/coons.md).
template <int M, int Cols>
Matrix<double, kPieces * 2 * M, Cols> hermite_pieces(const Matrix<double, 2 * M + 2, Cols>& jets) {
  static const LinearMap<2 * M + 2, 2 * M + 2> inverse(hermite_spline_inverse(M));
  static const LinearMap<kPieces * 2 * M, 2 * M + 2> extraction(hermite_spline_extraction(M));
  return extraction(inverse(jets));
}

// The end jets of a function along the edge in the edge parameter t (edge_parameter_sign).
template <int M, class Value>
auto edge_jets(const EndJet<Value>& tail, double tail_sign, const EndJet<Value>& head,
               double head_sign) {
  constexpr int kColumns = std::is_same_v<Value, double> ? 1 : 3;
  using Row = Matrix<double, 1, kColumns>;
  Matrix<double, 2 * M + 2, kColumns> jets;
  for (int k = 0; k <= M; ++k) {
    jets.row(k) = edge_parameter_sign(true, tail_sign, k) * Row(tail[k]);
    jets.row(M + 1 + k) = edge_parameter_sign(false, head_sign, k) * Row(head[k]);
  }
  return jets;
}

template <int M, class Jet>
auto hermite_spline_pieces(const Jet& tail, double tail_sign, const Jet& head, double head_sign) {
  const auto jets = edge_jets<M>(tail, tail_sign, head, head_sign);
  return Pieces<2 * M - 1, decltype(jets)::ColsAtCompileTime>{hermite_pieces<M>(jets)};
}

// Farin Sec. 6.9, per piece: h_k = sum_(i + l = k) C(A, i) C(B, l) / C(A + B, k) f_i g_l.
template <int A, int B, int Cols>
Pieces<A + B, Cols> product(const Pieces<A, 1>& f, const Pieces<B, Cols>& g) {
  static const Matrix<double, A + 1, B + 1> weights = [] {
    Matrix<double, A + 1, B + 1> w;
    for (int i = 0; i <= A; ++i) {
      for (int l = 0; l <= B; ++l)
        w(i, l) = spline::binomial(A, i) * spline::binomial(B, l) / spline::binomial(A + B, i + l);
    }
    return w;
  }();
  Pieces<A + B, Cols> h{Matrix<double, kPieces*(A + B + 1), Cols>::Zero()};
  for (int j = 0; j < kPieces; ++j) {
    for (int i = 0; i <= A; ++i) {
      const double fi = f.points(j * (A + 1) + i);
      for (int l = 0; l <= B; ++l) {
        h.points.row(j * (A + B + 1) + i + l) +=
            (weights(i, l) * fi) * g.points.row(j * (B + 1) + l);
      }
    }
  }
  return h;
}

// Farin Sec. 5.3: P / (b - a) (p_(k+1) - p_k) per piece.
template <int P, int Cols>
Pieces<P - 1, Cols> derivative(const Pieces<P, Cols>& a) {
  Pieces<P - 1, Cols> d;
  for (int j = 0; j < kPieces; ++j) {
    const double scale = P / piece_length(j);
    for (int k = 0; k < P; ++k) {
      d.points.row(j * P + k) =
          scale * (a.points.row(j * (P + 1) + k + 1) - a.points.row(j * (P + 1) + k));
    }
  }
  return d;
}

// spline::coefficients_in_space takes the smoothness of the pieces as given: the patch space
// must contain it (a knot of multiplicity at least degree - smoothness at every break).
Eigen::MatrixXd patch_space_coefficients(const spline::PiecewiseBezier& pieces) {
  for (int j = 1; j < pieces.piece_count(); ++j) {
    const int smoothness = std::min(pieces.smoothness[j - 1], kG2PatchDegree);
    if (spline::multiplicity(g2_patch_knots(), pieces.breaks[j]) < kG2PatchDegree - smoothness) {
      throw std::logic_error("g2_patch: the patch space is not C" + std::to_string(smoothness) +
                             " at the break " + std::to_string(pieces.breaks[j]));
    }
  }
  return spline::coefficients_in_space(pieces, kG2PatchDegree, g2_patch_knots());
}

// The map from the Bezier points of pieces of degree P that are C2 at the breaks (the products
// of Sec. 6.7 are) to the coefficients in the patch space: degree elevation to 11, then the
// blossoms.
template <int P>
const LinearMap<kG2PatchCount, kPieces*(P + 1)>& into_patch_space() {
  static const LinearMap<kG2PatchCount, kPieces*(P + 1)> map = [] {
    constexpr int kSize = kPieces * (P + 1);
    const spline::PiecewiseBezier unit{
        P, piece_breaks(), {2, 2}, Eigen::MatrixXd::Identity(kSize, kSize)};
    return LinearMap<kG2PatchCount, kSize>(
        patch_space_coefficients(spline::elevated(unit, kG2PatchDegree)));
  }();
  return map;
}

template <int P, int Cols>
G2Curve in_patch_space(const Pieces<P, Cols>& pieces) {
  return into_patch_space<P>()(pieces.points);
}

// Rows 3 e + k: the k-th derivative at t = e (e = 0, 1; k = 0..2) of a curve of the patch
// space, as a combination of its coefficients.
const LinearMap<6, kG2PatchCount>& end_derivatives() {
  static const LinearMap<6, kG2PatchCount> map = [] {
    Eigen::MatrixXd d = Eigen::MatrixXd::Zero(6, kG2PatchCount);
    for (int end = 0; end < 2; ++end) {
      const int span = end == 0 ? kG2PatchDegree : kG2PatchCount - 1;
      const spline::BasisDerivatives ders = spline::basis_function_derivatives(
          g2_patch_knots(), kG2PatchDegree, span, static_cast<double>(end), 2);
      for (int k = 0; k <= 2; ++k) {
        for (int j = 0; j <= kG2PatchDegree; ++j)
          d(3 * end + k, span - kG2PatchDegree + j) = ders[k][j];
      }
    }
    return LinearMap<6, kG2PatchCount>(d);
  }();
  return map;
}

// Column k: the quintic Hermite function H_k (spline/hermite.hpp) in the patch space.
const Matrix<double, kG2PatchCount, spline::kQuinticHermiteCount>& hermite_in_patch_space() {
  static const Matrix<double, kG2PatchCount, spline::kQuinticHermiteCount> table = [] {
    constexpr int kDegree = 5;
    spline::PiecewiseBezier hermite{kDegree, {0.0, 1.0}, {}, {}};
    hermite.points.resize(kDegree + 1, spline::kQuinticHermiteCount);
    for (int k = 0; k < spline::kQuinticHermiteCount; ++k) {
      const ScalarCurve h = spline::quintic_hermite_bezier(k);
      for (int i = 0; i <= kDegree; ++i) hermite.points(i, k) = h.control_points()[i][0];
    }
    const Eigen::MatrixXd coefficients = patch_space_coefficients(
        spline::elevated(spline::refined(hermite, piece_breaks()), kG2PatchDegree));
    require_size(coefficients, kG2PatchCount, spline::kQuinticHermiteCount,
                 "of the Hermite functions");
    return Matrix<double, kG2PatchCount, spline::kQuinticHermiteCount>(coefficients);
  }();
  return table;
}

G2Curve reversed(const G2Curve& curve) {
  return curve.colwise().reverse();
}

}  // namespace

const std::vector<double>& g2_patch_knots() {
  static const std::vector<double> knots = [] {
    const int interior = kG2PatchDegree - 2;
    std::vector<double> result(kG2PatchDegree + 1, 0.0);
    result.insert(result.end(), interior, piece_breaks()[1]);
    result.insert(result.end(), interior, piece_breaks()[2]);
    result.insert(result.end(), kG2PatchDegree + 1, 1.0);
    return result;
  }();
  return knots;
}

Curve3 to_curve(const G2Curve& curve) {
  std::vector<Eigen::Vector3d> points(kG2PatchCount);
  for (int i = 0; i < kG2PatchCount; ++i) points[i] = curve.row(i).transpose();
  return Curve3(kG2PatchDegree, g2_patch_knots(), std::move(points));
}

// Sec. 6.7 on the Bezier pieces: Z = rho I' + sigma T,
// W = rho^2 I'' + 2 rho sigma T' + sigma^2 E + gamma I' + delta T.
G2Side g2_left_side(const EdgeEnd& tail, const EdgeEnd& head) {
  const auto i = hermite_spline_pieces<4>(tail.spanning, 1.0, head.spanning, 1.0);
  const auto t = hermite_spline_pieces<3>(tail.normal_cross, 1.0, head.normal_cross, -1.0);
  const auto e =
      hermite_spline_pieces<2>(tail.second_normal_cross, 1.0, head.second_normal_cross, 1.0);
  const auto rho = hermite_spline_pieces<2>(tail.r, -1.0, head.p, 1.0);
  const auto sigma = hermite_spline_pieces<2>(tail.s, 1.0, head.q, -1.0);
  const auto gamma = hermite_spline_pieces<2>(tail.c, -1.0, head.a, 1.0);
  const auto delta = hermite_spline_pieces<2>(tail.d, 1.0, head.b, -1.0);
  const auto di = derivative(i);
  const auto ddi = derivative(di);
  const auto dt = derivative(t);
  G2Side side;
  side.boundary = in_patch_space(i);
  side.inward_derivative = in_patch_space(product(rho, di)) + in_patch_space(product(sigma, t));
  side.second_inward_derivative = in_patch_space(product(product(rho, rho), ddi)) +
                                  2.0 * in_patch_space(product(product(rho, sigma), dt)) +
                                  in_patch_space(product(product(sigma, sigma), e)) +
                                  in_patch_space(product(gamma, di)) +
                                  in_patch_space(product(delta, t));
  return side;
}

// spline::coons_patch on fixed spaces: with F, G the curves in u and in v (one coordinate per
// column set), H the Hermite functions and C = D F the corner partials,
// P = (F - H C) H^T + H G^T.
G2Patch g2_coons_patch(const std::array<G2Side, 4>& sides) {
  const G2Side& south = sides[0];
  const G2Side& east = sides[1];
  const G2Side& north = sides[2];
  const G2Side& west = sides[3];
  // spline::coons_data_from_ccw_sides: north and west reversed, east and north cross
  // derivatives negated; in the order of the Hermite functions that blend them.
  const std::array<G2Curve, 6> in_u = {south.boundary,
                                       south.inward_derivative,
                                       south.second_inward_derivative,
                                       reversed(north.boundary),
                                       -reversed(north.inward_derivative),
                                       reversed(north.second_inward_derivative)};
  const std::array<G2Curve, 6> in_v = {reversed(west.boundary),
                                       reversed(west.inward_derivative),
                                       reversed(west.second_inward_derivative),
                                       east.boundary,
                                       -east.inward_derivative,
                                       east.second_inward_derivative};
  const LinearMap<6, kG2PatchCount>& d = end_derivatives();
  const Matrix<double, kG2PatchCount, 6>& h = hermite_in_patch_space();
  std::array<Matrix<double, 6, 3>, 6> ends_u, ends_v;  // derivatives 0..2 at both ends
  for (int k = 0; k < 6; ++k) {
    ends_u[k] = d(in_u[k]);
    ends_v[k] = d(in_v[k]);
  }

  G2Patch patch;
  // Corner (i, j), partial (k, l): u-derivative k at u = i of the side v = j's curve l, and
  // v-derivative l at v = j of the side u = i's curve k.
  for (int corner = 0; corner < 4; ++corner) {
    const int ci = corner % 2, cj = corner / 2;
    for (int k = 0; k < 3; ++k) {
      for (int l = 0; l < 3; ++l) {
        const double distance =
            (ends_u[3 * cj + l].row(3 * ci + k) - ends_v[3 * ci + k].row(3 * cj + l)).norm();
        patch.corner_mismatch[corner] = std::max(patch.corner_mismatch[corner], distance);
      }
    }
  }

  std::array<Matrix<double, kG2PatchCount, kG2PatchCount>, 3> net;
  for (int c = 0; c < 3; ++c) {
    Matrix<double, kG2PatchCount, 6> f, g;
    Matrix<double, 6, 6> corners;
    for (int k = 0; k < 6; ++k) {
      f.col(k) = in_u[k].col(c);
      g.col(k) = in_v[k].col(c);
      corners.col(k) = ends_u[k].col(c);
    }
    const Matrix<double, kG2PatchCount, 6> f_minus_corners = f - h.lazyProduct(corners);
    net[c].noalias() = f_minus_corners.lazyProduct(h.transpose());
    net[c].noalias() += h.lazyProduct(g.transpose());
  }
  std::vector<Eigen::Vector3d> points(kG2PatchCount * kG2PatchCount);
  for (int i = 0; i < kG2PatchCount; ++i) {
    for (int j = 0; j < kG2PatchCount; ++j) {
      points[i * kG2PatchCount + j] = {net[0](i, j), net[1](i, j), net[2](i, j)};
    }
  }
  patch.surface = BSplineSurface(kG2PatchDegree, kG2PatchDegree, g2_patch_knots(), g2_patch_knots(),
                                 kG2PatchCount, kG2PatchCount, std::move(points));
  return patch;
}

}  // namespace meshspline::coons
