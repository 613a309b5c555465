#pragma once
// The Clough-Tocher split of one triangle and the 19 Bernstein-Bezier coefficients of its
// C1 piecewise cubic interpolant (Sharma & Sha 2008, Theorem 1 and Fig. 1). The triangle's
// vertices P1, P2, P3 may lie anywhere in R^3: every formula uses 3D edge vectors, never a
// projection. The coefficient type T is double for a scalar field and Eigen::Vector3d for a
// surface whose three coordinates are each interpolated the same way.
#include <Eigen/Core>
#include <array>

namespace meshspline::clough_tocher {

// c[0] .. c[18] hold c1 .. c19 of Fig. 1: c1..c3 at P1..P3, c4..c12 the ring around the
// vertices, c13..c15 next to the macro edges, c16..c19 around the split point P4.
template <class T>
using CloughTocherNet = std::array<T, 19>;

// Cubic Bernstein-Bezier coefficients on a triangle (A, B, C), b_ijk with i + j + k = 3 for
// A^i B^j C^k, in the order (300, 210, 201, 120, 111, 102, 030, 021, 012, 003).
template <class T>
using CubicNet = std::array<T, 10>;

// Sub-triangle k of the split (k = 0, 1, 2): T1 = (P4, P1, P2), T2 = (P4, P2, P3),
// T3 = (P4, P3, P1), with P4 the centroid.
inline std::array<Eigen::Vector3d, 3> sub_triangle(const std::array<Eigen::Vector3d, 3>& p, int k) {
  const Eigen::Vector3d p4 = (p[0] + p[1] + p[2]) / 3.0;
  return {p4, p[k], p[(k + 1) % 3]};
}

// Theorem 1. value[i] is the data at P(i+1); derivative[i][j] (i != j) is the directional
// derivative at P(i+1) along the edge vector P(j+1) - P(i+1), i.e. grad_i . (Pj - Pi).
template <class T>
CloughTocherNet<T> clough_tocher_net(const std::array<Eigen::Vector3d, 3>& p,
                                     const std::array<T, 3>& value,
                                     const std::array<std::array<T, 3>, 3>& derivative) {
  CloughTocherNet<T> c;
  // Vertex i, its successor j and predecessor l around the triangle.
  auto toward = [&](int i, int j) -> T { return value[i] + derivative[i][j] / 3.0; };
  auto toward_centroid = [&](int i) -> T {
    const int j = (i + 1) % 3, l = (i + 2) % 3;
    return value[i] + (derivative[i][j] + derivative[i][l]) / 9.0;  // (P4 - Pi) / 3
  };
  c[0] = value[0], c[1] = value[1], c[2] = value[2];
  c[3] = toward(0, 1), c[4] = toward_centroid(0), c[5] = toward(0, 2);
  c[6] = toward(1, 2), c[7] = toward_centroid(1), c[8] = toward(1, 0);
  c[9] = toward(2, 0), c[10] = toward_centroid(2), c[11] = toward(2, 1);
  // h_i: position of the foot of P4 on edge (Pi, Pi+1), as a fraction of the edge.
  const Eigen::Vector3d p4 = (p[0] + p[1] + p[2]) / 3.0;
  auto h = [&](int i) {
    const Eigen::Vector3d e = p[(i + 1) % 3] - p[i];
    return (p4 - p[i]).dot(e) / e.squaredNorm();
  };
  // Cross-boundary derivative linear along each macro edge (Appendix A, Eq. (8)).
  auto edge_interior = [&](double hi, const T& a_near_centroid, const T& b_near_centroid,
                           const T& a, const T& a_toward_b, const T& b_toward_a, const T& b) -> T {
    return (a_near_centroid + b_near_centroid + (hi - 1.0) * a + (2.0 - 3.0 * hi) * a_toward_b +
            (3.0 * hi - 1.0) * b_toward_a - hi * b) /
           2.0;
  };
  c[12] = edge_interior(h(0), c[4], c[7], c[0], c[3], c[8], c[1]);
  c[13] = edge_interior(h(1), c[7], c[10], c[1], c[6], c[11], c[2]);
  c[14] = edge_interior(h(2), c[10], c[4], c[2], c[9], c[5], c[0]);
  // C1 across the three split edges: each coefficient next to P4 is the mean of its three
  // neighbours, since P4 is the centroid.
  c[15] = (c[14] + c[4] + c[12]) / 3.0;
  c[16] = (c[12] + c[7] + c[13]) / 3.0;
  c[17] = (c[13] + c[10] + c[14]) / 3.0;
  c[18] = (c[17] + c[15] + c[16]) / 3.0;
  return c;
}

// The 10 coefficients of sub-triangle k, ordered as CubicNet for (P4, Pk, Pk+1).
template <class T>
CubicNet<T> piece_net(const CloughTocherNet<T>& c, int k) {
  static constexpr int kIndex[3][10] = {{19, 16, 17, 5, 13, 8, 1, 4, 9, 2},
                                        {19, 17, 18, 8, 14, 11, 2, 7, 12, 3},
                                        {19, 18, 16, 11, 15, 5, 3, 10, 6, 1}};
  CubicNet<T> b;
  for (int m = 0; m < 10; ++m) b[m] = c[kIndex[k][m] - 1];
  return b;
}

}  // namespace meshspline::clough_tocher
