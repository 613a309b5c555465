#pragma once
// The cubic normal field along an edge curve (seed 001 Sec. 3.1.2):
//   N(x) = (1 - x) n0 + x n1 + phi2(x) a2 + phi3(x) a3                       (3.32)
// with the integrated Legendre polynomials phi2 = x (x - 1), phi3 = x (x - 1)(2x - 1), whose
// derivatives are the shifted Legendre polynomials P1, P2. N . X' is a quintic that vanishes
// at the ends (the Eq. 4.58 tangents are orthogonal to n0, n1); making it vanish at four
// interior points makes it vanish everywhere (3.35-3.37). Because int phi_i' phi_j' =
// delta_ij / (2i - 1) and int (n1 - n0) . phi_i' = 0,
//   int_0^1 |N'|^2 = |n1 - n0|^2 + |a2|^2 / 3 + |a3|^2 / 5                   (3.38-3.39)
// so the Lagrange system (3.40) is a minimum weighted-norm solution of the four constraints,
// found here with a rank-revealing complete orthogonal decomposition: it stays stable where
// the constraints become dependent (a straight edge, Appendix A).
// Derivation: scripts/derivations/biquartic_cubic_normal.py.
#include <Eigen/Core>

#include "biquartic/hermite_curve.hpp"

namespace meshspline::biquartic {

struct CubicNormal {
  Eigen::Vector3d n0, n1, a2, a3;

  Eigen::Vector3d derivative(double x, int order) const;  // order 0 is the value
  Eigen::Vector3d value(double x) const { return derivative(x, 0); }
  double energy() const;  // int_0^1 |N'|^2
};

// N(1 - x): phi2 is symmetric, phi3 antisymmetric.
CubicNormal reversed(const CubicNormal& normal);

// How well a normal solve met its linear conditions.
struct CubicNormalFit {
  CubicNormal normal;
  int rank = 0;         // of the constraint matrix (4 or 6 generically, less when degenerate)
  double residual = 0;  // largest |row . a - rhs| of the constraints, rows scaled to unit size
};

// Eq. 3.36-3.40: N(0) = n0, N(1) = n1, N . X' = 0 on the whole curve, int |N'|^2 minimal.
CubicNormalFit minimal_cubic_normal(const HermiteCurve& curve, const Eigen::Vector3d& n0,
                                    const Eigen::Vector3d& n1);

// The end cross slopes of a normal field: the derivative of N along the edge, leaving each
// end, against m = n x (unit tangent leaving that end). Prescribing them makes the edge
// normals meeting at a vertex agree on the mixed second fundamental form there (see
// curve_net.hpp).
struct EndCrossSlopes {
  double start = 0;  // N'(0) . (n0 x X'(0)/|X'(0)|)
  double end = 0;    // (-N'(1)) . (n1 x (-X'(1))/|X'(1)|)
};
EndCrossSlopes end_cross_slopes(const HermiteCurve& curve, const CubicNormal& normal);

// As minimal_cubic_normal with the end cross slopes prescribed as well (six conditions on
// the six unknowns; the energy picks among solutions where they are dependent).
CubicNormalFit cubic_normal_with_cross_slopes(const HermiteCurve& curve, const Eigen::Vector3d& n0,
                                              const Eigen::Vector3d& n1,
                                              const EndCrossSlopes& slopes);

// The cost of changing each end cross slope of the normal of cubic_normal_with_cross_slopes:
// the energy int |N'|^2 grows by cost * change^2 at that end (the other end held); infinite
// where the conditions cannot follow the change (a planar curve with equal end normals keeps
// both slopes at zero).
EndCrossSlopes cross_slope_costs(const HermiteCurve& curve, const Eigen::Vector3d& n0,
                                 const Eigen::Vector3d& n1);

// True where N(x) points against the linear blend (1 - x) n0 + x n1 somewhere on a grid of
// [0, 1] (or vanishes): the field has turned over, and patches that follow it fold.
bool turns_over(const CubicNormal& normal);

}  // namespace meshspline::biquartic
