#include "biquartic/biquartic_patch.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include "biquartic/constrained_minimum.hpp"
#include "biquartic/shape_functions.hpp"

namespace meshspline::biquartic {
namespace {

using Coefficients = std::array<Eigen::Vector3d, 25>;
constexpr int slot(int i, int j) {
  return 5 * i + j;
}

// The unknown coefficients, in the order of the solution vector (3 scalars each): the four
// twists, then (biquartic only) the mid-edge slope terms and the middle node.
constexpr std::array<int, 9> kUnknown = {slot(2, 2), slot(3, 2), slot(2, 3), slot(3, 3), slot(4, 2),
                                         slot(4, 3), slot(2, 4), slot(3, 4), slot(4, 4)};
constexpr int kPointsPerSide = 6;

// Thin-plate energy of X = sum c_ij f_i(u) f_j(v) per coordinate: c^T Q c.
Eigen::Matrix<double, 25, 25> make_thin_plate_matrix() {
  const Eigen::Matrix<double, 5, 5> g0 = shape_gram(0);
  const Eigen::Matrix<double, 5, 5> g1 = shape_gram(1);
  const Eigen::Matrix<double, 5, 5> g2 = shape_gram(2);
  Eigen::Matrix<double, 25, 25> q;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k)
        for (int l = 0; l < 5; ++l)
          q(slot(i, j), slot(k, l)) =
              g2(i, k) * g0(j, l) + 2 * g1(i, k) * g1(j, l) + g0(i, k) * g2(j, l);
  return q;
}

const Eigen::Matrix<double, 25, 25>& thin_plate_matrix() {
  static const Eigen::Matrix<double, 25, 25> q = make_thin_plate_matrix();
  return q;
}

// The coefficients the boundary fixes (zero at the unknowns and the vanishing value terms).
Coefficients known_coefficients(const PatchBoundaryCurves& s) {
  Coefficients c;
  c.fill(Eigen::Vector3d::Zero());
  c[slot(0, 0)] = s.south.curve.p0;
  c[slot(1, 0)] = s.south.curve.p1;
  c[slot(0, 1)] = s.north.curve.p0;
  c[slot(1, 1)] = s.north.curve.p1;
  c[slot(2, 0)] = s.south.curve.t0;
  c[slot(3, 0)] = s.south.curve.t1;
  c[slot(2, 1)] = s.north.curve.t0;
  c[slot(3, 1)] = s.north.curve.t1;
  c[slot(0, 2)] = s.west.curve.t0;
  c[slot(0, 3)] = s.west.curve.t1;
  c[slot(1, 2)] = s.east.curve.t0;
  c[slot(1, 3)] = s.east.curve.t1;
  return c;
}

// One side: its normal, and which slots make up its cross-boundary derivative
// CBD(t) = sum_k c_{slot_k} f_k(t).
struct SideSlots {
  const BoundaryCurve* boundary;
  std::array<int, 5> slots;
};

std::array<SideSlots, 4> side_slots(const PatchBoundaryCurves& s) {
  return {{{&s.south, {slot(0, 2), slot(1, 2), slot(2, 2), slot(3, 2), slot(4, 2)}},
           {&s.north, {slot(0, 3), slot(1, 3), slot(2, 3), slot(3, 3), slot(4, 3)}},
           {&s.west, {slot(2, 0), slot(2, 1), slot(2, 2), slot(2, 3), slot(2, 4)}},
           {&s.east, {slot(3, 0), slot(3, 1), slot(3, 2), slot(3, 3), slot(3, 4)}}}};
}

// The conditions' points on each side (Chebyshev-Lobatto interior points) and the shape
// functions there.
struct ConditionPoint {
  double t;
  Eigen::Matrix<double, 5, 1> f;
};

const std::array<ConditionPoint, kPointsPerSide>& condition_points() {
  static const std::array<ConditionPoint, kPointsPerSide> points = [] {
    std::array<ConditionPoint, kPointsPerSide> result;
    for (int p = 1; p <= kPointsPerSide; ++p) {
      const double t = 0.5 * (1 - std::cos(std::numbers::pi * p / (kPointsPerSide + 1)));
      result[p - 1] = {t, shape_values(t)};
    }
    return result;
  }();
  return points;
}

// The bilinearly blended Coons patch of the four sides, S(u)(1 - v) + N(u) v + W(v)(1 - u) +
// E(v) u - (the bilinear interpolant of the corners): a bicubic with the patch's corner and
// tangent coefficients, Adini's twists X_uv(a, b) = N'(a) - S'(a) + E'(b) - W'(b) -
// (P00 - P10 - P01 + P11) and no mid-edge or middle terms.
Coefficients coons_coefficients(const PatchBoundaryCurves& s) {
  Coefficients c = known_coefficients(s);
  const Eigen::Vector3d bilinear_twist =
      c[slot(0, 0)] - c[slot(1, 0)] - c[slot(0, 1)] + c[slot(1, 1)];
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      const Eigen::Vector3d south = a == 0 ? s.south.curve.t0 : s.south.curve.t1;
      const Eigen::Vector3d north = a == 0 ? s.north.curve.t0 : s.north.curve.t1;
      const Eigen::Vector3d west = b == 0 ? s.west.curve.t0 : s.west.curve.t1;
      const Eigen::Vector3d east = b == 0 ? s.east.curve.t0 : s.east.curve.t1;
      c[slot(2 + a, 2 + b)] = north - south + east - west - bilinear_twist;
    }
  return c;
}

int unknown_index(int s, int unknowns) {
  for (int k = 0; k < unknowns; ++k)
    if (kUnknown[k] == s) return k;
  return -1;
}

}  // namespace

spline::BezierSurface bezier_from_coefficients(const Coefficients& c) {
  const Eigen::Matrix<double, 5, 5> b = shape_bernstein();
  std::vector<Eigen::Vector3d> points(25, Eigen::Vector3d::Zero());
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int a = 0; a < 5; ++a)
        for (int bb = 0; bb < 5; ++bb) points[5 * a + bb] += b(i, a) * b(j, bb) * c[slot(i, j)];
  return spline::BezierSurface(4, 4, std::move(points));
}

BiquarticPatch hermite_patch(const PatchBoundaryCurves& sides, PatchKind kind) {
  const int unknowns = kind == PatchKind::kBiquartic ? 9 : 4;
  Coefficients c = known_coefficients(sides);
  const double length =
      std::max({(c[slot(1, 0)] - c[slot(0, 0)]).norm(), (c[slot(1, 1)] - c[slot(0, 1)]).norm(),
                (c[slot(0, 1)] - c[slot(0, 0)]).norm(), (c[slot(1, 1)] - c[slot(1, 0)]).norm()});
  const double scale = length > 0 ? 1.0 / length : 1.0;

  Eigen::MatrixXd rows(4 * kPointsPerSide, 3 * unknowns);
  Eigen::VectorXd rhs(4 * kPointsPerSide);
  rows.setZero();
  int r = 0;
  for (const SideSlots& side : side_slots(sides)) {
    for (const auto& [t, f] : condition_points()) {
      Eigen::Vector3d n = side.boundary->normal.value(t);
      n /= n.norm();
      double known = 0;
      for (int k = 0; k < 5; ++k) {
        const int u = unknown_index(side.slots[k], unknowns);
        if (u >= 0)
          rows.block<1, 3>(r, 3 * u) += scale * f(k) * n.transpose();
        else
          known += scale * f(k) * n.dot(c[side.slots[k]]);
      }
      rhs(r++) = -known;
    }
  }

  // The thin-plate energy of the change from the Coons patch of the sides, not of the patch
  // (the paper's 3.54-3.56): where the sides already determine the surface (a translational
  // one, e.g. a cylinder piece) the patch is the Coons patch, elsewhere a correction of it;
  // the patch's own energy pulls the interior flat. The known coefficients are the Coons
  // patch's, so with z_C its unknowns the energy is (z - z_C)^T H (z - z_C).
  const Eigen::Matrix<double, 25, 25>& q = thin_plate_matrix();
  const Coefficients coons = coons_coefficients(sides);
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(3 * unknowns, 3 * unknowns);
  Eigen::VectorXd coons_unknowns(3 * unknowns);
  for (int a = 0; a < unknowns; ++a) {
    for (int b = 0; b < unknowns; ++b)
      h.block<3, 3>(3 * a, 3 * b) = q(kUnknown[a], kUnknown[b]) * Eigen::Matrix3d::Identity();
    coons_unknowns.segment<3>(3 * a) = coons[kUnknown[a]];
  }
  const Eigen::VectorXd g = -(h * coons_unknowns);

  const ConstrainedMinimum solution = constrained_minimum(h, g, rows, rhs);
  for (int a = 0; a < unknowns; ++a) c[kUnknown[a]] = solution.z.segment<3>(3 * a);

  BiquarticPatch patch;
  patch.surface = bezier_from_coefficients(c);
  patch.rank = solution.rank;
  patch.g1_residual = solution.residual;
  return patch;
}

}  // namespace meshspline::biquartic
