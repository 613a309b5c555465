#pragma once
// The cubic Hermite curve of one mesh edge (seed 001 Sec. 2.2, Eq. 2.16) with end tangents
// orthogonal to the vertex normals (compatibility condition 2.2), directed as in Eq. 4.58.
#include <Eigen/Core>

namespace meshspline::biquartic {

// X(x) = H0(x) p0 + H1(x) p1 + T0(x) t0 + T1(x) t1 on [0, 1] (Eq. 2.16).
struct HermiteCurve {
  Eigen::Vector3d p0, t0, p1, t1;

  Eigen::Vector3d derivative(double x, int order) const;  // order 0 is the position
  Eigen::Vector3d position(double x) const { return derivative(x, 0); }
};

// The same curve run backwards: Y(x) = X(1 - x).
HermiteCurve reversed(const HermiteCurve& curve);

// Eq. 4.58: the tangent at p orthogonal to the unit normal n, in the plane of n and q - p,
// pointing towards q, with the chord length |q - p| as magnitude (so it is q - p when
// n . (q - p) = 0). Zero when q - p is parallel to n.
Eigen::Vector3d end_tangent(const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                            const Eigen::Vector3d& q);

// The magnitude of both end tangents of an edge curve. The paper fixes only their directions.
enum class TangentLength {
  // 2 |p1 - p0| / (1 + cos(phi / 2)), phi the angle between the two end tangents: on a
  // circular arc the cubic whose midpoint lies on the arc (deviation 2.7e-4 R on a quarter
  // circle, against 0.043 R with the chord); |p1 - p0| where the tangents are parallel.
  kArc,
  kChord,  // |p1 - p0|, as Eq. 4.58 writes it
};

// The arc rule's factor 2 / (1 + cos(phi / 2)) for unit end tangents u0, u1 (from 1 at
// phi = 0 to 2 at phi = pi).
double arc_tangent_factor(const Eigen::Vector3d& u0, const Eigen::Vector3d& u1);

// The edge curve from p0 to p1 with the Eq. 4.58 directions at both ends and the given
// magnitude. Its tangents are zero where an end tangent is (end_tangent).
HermiteCurve edge_curve(const Eigen::Vector3d& p0, const Eigen::Vector3d& n0,
                        const Eigen::Vector3d& p1, const Eigen::Vector3d& n1,
                        TangentLength length = TangentLength::kArc);

}  // namespace meshspline::biquartic
