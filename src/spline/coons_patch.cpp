#include "spline/coons_patch.hpp"

#include <string>
#include <utility>
#include <vector>

#include "meshspline/error.hpp"
#include "spline/coefficient_spline.hpp"
#include "spline/compatible_curves.hpp"
#include "spline/hermite.hpp"
#include "spline/piecewise_bezier.hpp"
#include "spline/recent_spaces_cache.hpp"
#include "spline/reversed_curve.hpp"

namespace meshspline::spline {
namespace {

constexpr int kBlendDegree = 5;

// The six curves of one direction in the order of the Hermite functions that blend them:
// curve k is weighted by H_k of the other parameter.
struct DirectionData {
  std::array<const Curve3*, kQuinticHermiteCount> curves;
  std::array<std::string, kQuinticHermiteCount> names;
};

DirectionData curves_in_u(const CoonsBoundaryData& data) {
  return {{&data.v0.boundary, &data.v0.cross_derivative, &data.v0.second_cross_derivative,
           &data.v1.boundary, &data.v1.cross_derivative, &data.v1.second_cross_derivative},
          {"S(u, 0)", "S_v(u, 0)", "S_vv(u, 0)", "S(u, 1)", "S_v(u, 1)", "S_vv(u, 1)"}};
}

DirectionData curves_in_v(const CoonsBoundaryData& data) {
  return {{&data.u0.boundary, &data.u0.cross_derivative, &data.u0.second_cross_derivative,
           &data.u1.boundary, &data.u1.cross_derivative, &data.u1.second_cross_derivative},
          {"S(0, v)", "S_u(0, v)", "S_uu(0, v)", "S(1, v)", "S_u(1, v)", "S_uu(1, v)"}};
}

// `what` names the curve in the message, e.g. "the curve S_v(u, 0)".
void validate(const Curve3& curve, const std::string& what) {
  if (curve.control_points().empty()) throw InputError("Coons patch: " + what + " is empty");
  if (curve.domain_start() != 0.0 || curve.domain_end() != 1.0) {
    throw InputError("Coons patch: " + what + " has the domain [" +
                     std::to_string(curve.domain_start()) + ", " +
                     std::to_string(curve.domain_end()) + "], expected [0, 1]");
  }
}

void validate(const DirectionData& direction) {
  for (std::size_t k = 0; k < direction.curves.size(); ++k) {
    validate(*direction.curves[k], "the curve " + direction.names[k]);
  }
}

// One direction in its common spline space (degree max(5, highest curve degree), merged
// knots): the six curves' control points (count x 3 each) and the six Hermite functions'
// coefficients (column k holds H_k as a function of this parameter).
struct DirectionSplines {
  int degree = 0;
  std::vector<double> knots;
  std::array<Eigen::MatrixXd, kQuinticHermiteCount> curves;
  Eigen::MatrixXd hermite;
};

// The Hermite functions' coefficients in one space (column k: H_k), computed once per space.
struct HermiteInSpace {
  Eigen::MatrixXd coefficients;
};

HermiteInSpace hermite_in_space(const PiecewiseBezier& space, const std::vector<double>& knots) {
  Eigen::MatrixXd hermite(static_cast<Eigen::Index>(knots.size()) - space.degree - 1,
                          kQuinticHermiteCount);
  for (int k = 0; k < kQuinticHermiteCount; ++k) {
    const PiecewiseBezier h = refined(
        elevated(to_piecewise_bezier(quintic_hermite_bezier(k)), space.degree), space.breaks);
    hermite.col(k) = coefficients_in_space(h, space.degree, knots);
  }
  return {hermite};
}

// By knot insertion and degree elevation (stable for any knots of the curves).
DirectionSplines compatible_direction_splines(const DirectionData& direction) {
  std::vector<CoefficientSpline> splines;
  for (const Curve3* curve : direction.curves) splines.push_back(to_coefficient_spline(*curve));
  for (int k = 0; k < kQuinticHermiteCount; ++k) {
    splines.push_back(to_coefficient_spline(quintic_hermite_bezier(k)));
  }
  const std::vector<CoefficientSpline> compatible = make_compatible(splines, kBlendDegree);
  DirectionSplines result;
  result.degree = compatible.front().degree;
  result.knots = compatible.front().knots;
  result.hermite.resize(compatible.front().count(), kQuinticHermiteCount);
  for (int k = 0; k < kQuinticHermiteCount; ++k) {
    result.curves[static_cast<std::size_t>(k)] =
        compatible[static_cast<std::size_t>(k)].coefficients;
    result.hermite.col(k) =
        compatible[static_cast<std::size_t>(kQuinticHermiteCount + k)].coefficients;
  }
  return result;
}

// The curves at degree max(5, highest degree) in the B-spline space that holds them all (each
// knot value at the largest multiplicity it gets in any curve). Where all curves have the same
// knot values (seed 000's curves: 1/3 and 2/3) this goes through their Bezier pieces and
// per-space matrices; otherwise through knot insertion, since blossoming from the short pieces
// that merged knots can make would amplify rounding.
DirectionSplines direction_splines(const DirectionData& direction) {
  std::vector<PiecewiseBezier> pieces;
  int degree = kBlendDegree;
  for (const Curve3* curve : direction.curves) {
    pieces.push_back(to_piecewise_bezier(*curve));
    if (pieces.back().breaks != pieces.front().breaks) {
      return compatible_direction_splines(direction);
    }
    degree = std::max(degree, curve->degree());
  }
  PiecewiseBezier space = elevated(pieces.front(), degree);
  for (PiecewiseBezier& piece : pieces) {
    piece = elevated(piece, degree);
    for (std::size_t j = 0; j < space.smoothness.size(); ++j) {
      space.smoothness[j] = std::min(space.smoothness[j], piece.smoothness[j]);
    }
  }
  DirectionSplines result;
  result.degree = degree;
  result.knots = bspline_knots(space);
  for (int k = 0; k < kQuinticHermiteCount; ++k) {
    result.curves[static_cast<std::size_t>(k)] =
        coefficients_in_space(pieces[static_cast<std::size_t>(k)], degree, result.knots);
  }
  result.hermite = recent_spaces_lookup<HermiteInSpace>(degree, result.knots, 0, [&] {
                     return hermite_in_space(space, result.knots);
                   }).coefficients;
  return result;
}

// jet[c][m] = d^m / dt^m of the side's curve c (boundary, cross, second cross) at t.
CornerJet side_jet(const CoonsSide& side, double t) {
  const std::array<const Curve3*, 3> curves = {&side.boundary, &side.cross_derivative,
                                               &side.second_cross_derivative};
  CornerJet jet;
  for (int c = 0; c < 3; ++c) {
    const auto ders = curves[static_cast<std::size_t>(c)]->derivatives(t, 2);
    for (int m = 0; m < 3; ++m) jet[c][m] = ders[static_cast<std::size_t>(m)];
  }
  return jet;
}

}  // namespace

CoonsBoundaryData coons_data_from_ccw_sides(const std::array<CoonsCcwSide, 4>& sides) {
  static constexpr std::array<const char*, 4> kSideNames = {"south", "east", "north", "west"};
  for (std::size_t k = 0; k < sides.size(); ++k) {
    const std::string side = std::string("the ") + kSideNames[k] + " side's ";
    validate(sides[k].boundary, side + "boundary curve");
    validate(sides[k].inward_derivative, side + "inward derivative curve");
    validate(sides[k].second_inward_derivative, side + "second inward derivative curve");
  }
  const CoonsCcwSide& south = sides[0];
  const CoonsCcwSide& east = sides[1];
  const CoonsCcwSide& north = sides[2];
  const CoonsCcwSide& west = sides[3];
  CoonsBoundaryData data;
  data.v0 = {south.boundary, south.inward_derivative, south.second_inward_derivative};
  data.u1 = {east.boundary, scaled(east.inward_derivative, -1.0), east.second_inward_derivative};
  data.v1 = {reversed(north.boundary), reversed(scaled(north.inward_derivative, -1.0)),
             reversed(north.second_inward_derivative)};
  data.u0 = {reversed(west.boundary), reversed(west.inward_derivative),
             reversed(west.second_inward_derivative)};
  return data;
}

// On the side v = j the curve index is l and the derivative order k; on u = i the reverse.
std::array<CornerJet, kCoonsCornerCount> corner_jets_from_v_sides(const CoonsBoundaryData& data) {
  validate(curves_in_u(data));
  std::array<CornerJet, kCoonsCornerCount> jets;
  for (int corner = 0; corner < kCoonsCornerCount; ++corner) {
    const CornerJet jet = side_jet(corner / 2 == 0 ? data.v0 : data.v1, corner % 2);
    for (int k = 0; k < 3; ++k) {
      for (int l = 0; l < 3; ++l) jets[corner][k][l] = jet[l][k];
    }
  }
  return jets;
}

std::array<CornerJet, kCoonsCornerCount> corner_jets_from_u_sides(const CoonsBoundaryData& data) {
  validate(curves_in_v(data));
  std::array<CornerJet, kCoonsCornerCount> jets;
  for (int corner = 0; corner < kCoonsCornerCount; ++corner) {
    jets[corner] = side_jet(corner % 2 == 0 ? data.u0 : data.u1, corner / 2);
  }
  return jets;
}

std::vector<CoonsCornerMismatch> coons_corner_mismatches(const CoonsBoundaryData& data) {
  const auto from_v = corner_jets_from_v_sides(data);
  const auto from_u = corner_jets_from_u_sides(data);
  std::vector<CoonsCornerMismatch> mismatches;
  for (int corner = 0; corner < kCoonsCornerCount; ++corner) {
    for (int k = 0; k < 3; ++k) {
      for (int l = 0; l < 3; ++l) {
        mismatches.push_back(
            {corner % 2, corner / 2, k, l, from_v[corner][k][l], from_u[corner][k][l]});
      }
    }
  }
  return mismatches;
}

// Sec. 6.7 / [31]: P = P1 + P2 - P12 with
//   P1(u, v) = sum_l f_l(u) H_l(v),  P2(u, v) = sum_k H_k(u) g_k(v),
//   P12(u, v) = sum_{k,l} c_kl H_k(u) H_l(v),
// f_l the curves in u, g_k the curves in v, c_kl the corner partial (k mod 3, l mod 3) at the
// corner (k / 3, l / 3). In the common spline spaces of u and v each term is a sum of outer
// products of coefficient vectors, per coordinate:
//   P = F HV^T + HU G^T - HU C HV^T = (F - HU C) HV^T + HU G^T.
BSplineSurface coons_patch(const CoonsBoundaryData& data) {
  const DirectionData in_u = curves_in_u(data);
  const DirectionData in_v = curves_in_v(data);
  validate(in_u);
  validate(in_v);
  const DirectionSplines u = direction_splines(in_u);
  const DirectionSplines v = direction_splines(in_v);
  const auto jets = corner_jets_from_v_sides(data);

  const Eigen::Index count_u = u.hermite.rows();
  const Eigen::Index count_v = v.hermite.rows();
  std::array<Eigen::MatrixXd, 3> net;
  for (int c = 0; c < 3; ++c) {
    Eigen::MatrixXd f(count_u, kQuinticHermiteCount);
    Eigen::MatrixXd g(count_v, kQuinticHermiteCount);
    Eigen::MatrixXd corner(kQuinticHermiteCount, kQuinticHermiteCount);
    for (int k = 0; k < kQuinticHermiteCount; ++k) {
      f.col(k) = u.curves[static_cast<std::size_t>(k)].col(c);
      g.col(k) = v.curves[static_cast<std::size_t>(k)].col(c);
      for (int l = 0; l < kQuinticHermiteCount; ++l) {
        corner(k, l) = jets[k / 3 + 2 * (l / 3)][k % 3][l % 3](c);
      }
    }
    net[c] = (f - u.hermite * corner) * v.hermite.transpose() + u.hermite * g.transpose();
  }
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<std::size_t>(count_u * count_v));
  for (Eigen::Index i = 0; i < count_u; ++i) {
    for (Eigen::Index j = 0; j < count_v; ++j) {
      points.emplace_back(net[0](i, j), net[1](i, j), net[2](i, j));
    }
  }
  return BSplineSurface(u.degree, v.degree, u.knots, v.knots, static_cast<int>(count_u),
                        static_cast<int>(count_v), std::move(points));
}

}  // namespace meshspline::spline
