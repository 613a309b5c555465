#include "coons/edge_curves.hpp"

#include <array>
#include <type_traits>
#include <vector>

#include "coons/hermite_spline.hpp"
#include "spline/compatible_curves.hpp"
#include "spline/derivative_curve.hpp"
#include "spline/hermite.hpp"
#include "spline/product.hpp"

namespace meshspline::coons {
namespace {

using Eigen::Vector3d;
using Scalar = ScalarCurve::Point;

// The end jet of a vertex as derivatives in the edge parameter t (edge_parameter_sign).
template <class Value>
auto edge_jet(const EndJet<Value>& jet, bool at_tail, double sign, int order) {
  using Point = std::conditional_t<std::is_same_v<Value, double>, Scalar, Vector3d>;
  std::vector<Point> result;
  for (int k = 0; k <= order; ++k)
    result.push_back(Point(edge_parameter_sign(at_tail, sign, k) * jet[k]));
  return result;
}

// One function along the edge: its end jet at the tail and at the head, with the sign each
// end's quantity takes in the edge's frame.
template <class Jet>
struct EdgeFunction {
  Jet* tail;
  double tail_sign;
  Jet* head;
  double head_sign;
};

template <class Jet>
EdgeFunction<Jet> function(Jet& tail, double tail_sign, Jet& head, double head_sign) {
  return {&tail, tail_sign, &head, head_sign};
}

// The derivatives from..to at t = 0 (rows 0..to-from), then at t = 1, of the Hermite Bezier
// through the derivatives 0..from-1 at t = 0 (the first `from` columns) and at t = 1: a fixed
// linear map for each (from, to), computed once.
const Eigen::MatrixXd& hermite_bezier_end_derivatives(int from, int to) {
  static const auto maps = [] {
    std::array<std::array<Eigen::MatrixXd, kEndJetOrder + 1>, kEndJetOrder + 1> result;
    for (int f = 1; f <= kEndJetOrder; ++f) {
      for (int t = f; t <= kEndJetOrder; ++t) {
        const int count = t - f + 1;
        Eigen::MatrixXd map(2 * count, 2 * f);
        for (int column = 0; column < 2 * f; ++column) {
          std::vector<Scalar> jet0(f, Scalar::Zero()), jet1(f, Scalar::Zero());
          (column < f ? jet0[column] : jet1[column - f])[0] = 1.0;
          const ScalarCurve curve = spline::hermite_bezier(jet0, jet1);
          const std::vector<Scalar> at0 = curve.derivatives(0.0, t);
          const std::vector<Scalar> at1 = curve.derivatives(1.0, t);
          for (int k = f; k <= t; ++k) {
            map(k - f, column) = at0[k][0];
            map(count + k - f, column) = at1[k][0];
          }
        }
        result[f][t] = map;
      }
    }
    return result;
  }();
  return maps[from][to];
}

// Derivatives `from`..`to` of the Hermite Bezier through the jets of order < from, written back.
template <class Jet>
void propose(const EdgeFunction<Jet>& f, int from, int to) {
  const Eigen::MatrixXd& map = hermite_bezier_end_derivatives(from, to);
  const int count = to - from + 1;
  using Value = typename Jet::value_type;
  const auto jet_value = [&](int column) -> Value {
    return column < from
               ? edge_parameter_sign(true, f.tail_sign, column) * (*f.tail)[column]
               : edge_parameter_sign(false, f.head_sign, column - from) * (*f.head)[column - from];
  };
  for (int k = from; k <= to; ++k) {
    Value at_tail = map(k - from, 0) * jet_value(0);
    Value at_head = map(count + k - from, 0) * jet_value(0);
    for (int column = 1; column < 2 * from; ++column) {
      at_tail = at_tail + map(k - from, column) * jet_value(column);
      at_head = at_head + map(count + k - from, column) * jet_value(column);
    }
    (*f.tail)[k] = edge_parameter_sign(true, f.tail_sign, k) * at_tail;
    (*f.head)[k] = edge_parameter_sign(false, f.head_sign, k) * at_head;
  }
}

template <class Jet>
auto interpolate(const EdgeFunction<Jet>& f, int order) {
  return hermite_spline(edge_jet(*f.tail, true, f.tail_sign, order),
                        edge_jet(*f.head, false, f.head_sign, order));
}

template <class Jet>
auto interpolate_bezier(const EdgeFunction<Jet>& f, int order) {
  return spline::hermite_bezier(edge_jet(*f.tail, true, f.tail_sign, order),
                                edge_jet(*f.head, false, f.head_sign, order));
}

// Appendix A needs q, s != 0 along the edge, and sigma (s at the tail, -q at the head) has
// these end values. Where the proposed second derivatives would bring the second (or second to
// last) control point of its cubic B-spline (Appendix E: c[2] = v0 + d0/3 + e0/27) below a
// third of the end value, they are raised to that bound, which keeps sigma away from zero
// whenever c[1] and c[4] are (those depend only on the end values and first derivatives).
void keep_away_from_zero(const EdgeFunction<ScalarEndJet>& sigma) {
  const double v0 = (*sigma.tail)[0] * sigma.tail_sign;
  const double d0 = -(*sigma.tail)[1] * sigma.tail_sign;  // edge-parameter derivatives
  const double v1 = (*sigma.head)[0] * sigma.head_sign;
  const double d1 = (*sigma.head)[1] * sigma.head_sign;
  if (!(v0 * v1 > 0)) return;
  const double side = v0 > 0 ? 1.0 : -1.0;
  const double e0 = (*sigma.tail)[2] * sigma.tail_sign, e1 = (*sigma.head)[2] * sigma.head_sign;
  const double e0_min = side * (-18.0 * v0 - 9.0 * d0), e1_min = side * (-18.0 * v1 + 9.0 * d1);
  if (side * e0 < e0_min) (*sigma.tail)[2] = side * e0_min * sigma.tail_sign;
  if (side * e1 < e1_min) (*sigma.head)[2] = side * e1_min * sigma.head_sign;
}

}  // namespace

void propose_edge_derivatives(EdgeEnd& tail, EdgeEnd& head) {
  propose(function(tail.spanning, 1.0, head.spanning, 1.0), 3, 4);
  propose(function(tail.normal_cross, 1.0, head.normal_cross, -1.0), 2, 3);
}

void propose_left_scalar_derivatives(EdgeEnd& tail, EdgeEnd& head) {
  propose(function(tail.r, -1.0, head.p, 1.0), 2, 2);
  const auto sigma = function(tail.s, 1.0, head.q, -1.0);
  propose(sigma, 2, 2);
  keep_away_from_zero(sigma);
}

spline::CoonsCcwSide g1_left_side(const EdgeEnd& tail, const EdgeEnd& head) {
  const Curve3 i = interpolate(function(tail.spanning, 1.0, head.spanning, 1.0), 2);
  const Curve3 t = interpolate(function(tail.normal_cross, 1.0, head.normal_cross, -1.0), 2);
  const auto rho = function(tail.r, -1.0, head.p, 1.0);
  const auto sigma = function(tail.s, 1.0, head.q, -1.0);
  const Curve3 z =
      spline::add(spline::multiply(interpolate_bezier(rho, 1), spline::derivative_curve(i)),
                  spline::multiply(interpolate_bezier(sigma, 1), t));
  return {i, z, z};
}

spline::CoonsBoundaryData g1_second_cross_derivatives(spline::CoonsBoundaryData data) {
  // Side v = j takes, at u = i, S_vv from the boundary of side u = i and S_uvv from its cross
  // derivative; side u = i the same from the sides v = j.
  const auto second = [](const spline::CoonsSide& start, const spline::CoonsSide& end, double at) {
    const auto jet = [at](const spline::CoonsSide& side) {
      return std::vector<Vector3d>{side.boundary.derivatives(at, 2)[2],
                                   side.cross_derivative.derivatives(at, 2)[2], Vector3d::Zero()};
    };
    return spline::hermite_bezier(jet(start), jet(end));
  };
  const spline::CoonsBoundaryData in = data;
  data.v0.second_cross_derivative = second(in.u0, in.u1, 0.0);
  data.v1.second_cross_derivative = second(in.u0, in.u1, 1.0);
  data.u0.second_cross_derivative = second(in.v0, in.v1, 0.0);
  data.u1.second_cross_derivative = second(in.v0, in.v1, 1.0);
  return data;
}

}  // namespace meshspline::coons
