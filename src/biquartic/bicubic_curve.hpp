#pragma once
// The edge curve of the bicubic variant (seed 001 Sec. 4.2): the normal varies linearly,
// N(x) = (1 - x) n0 + x n1 (4.69), and the cubic Hermite curve is made to satisfy
// N . X' = 0: t0 . n0 = 0, t1 . n1 = 0 and the cubic N . X' vanishing at two interior points
// (4.70-4.79), the two remaining degrees of freedom minimizing int |X''|^2 (4.80-4.82).
// It fails when n0 and n1 are parallel but not orthogonal to p1 - p0 (then n . X' = 0 along
// the whole curve contradicts n . (p1 - p0) != 0).
// Derivation: scripts/derivations/biquartic_bicubic_curve.py.
#include <Eigen/Core>
#include <optional>

#include "biquartic/hermite_curve.hpp"

namespace meshspline::biquartic {

struct BicubicCurveFit {
  HermiteCurve curve;
  double residual = 0;  // largest |N . X'| / |p1 - p0| of the four conditions
};

// The minimal-energy curve; residual > 0 beyond rounding means no such curve exists.
BicubicCurveFit bicubic_edge_curve(const Eigen::Vector3d& p0, const Eigen::Vector3d& n0,
                                   const Eigen::Vector3d& p1, const Eigen::Vector3d& n1);

}  // namespace meshspline::biquartic
