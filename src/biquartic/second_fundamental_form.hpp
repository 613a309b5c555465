#pragma once
// A second fundamental form on the tangent plane of a mesh vertex, II(a, b) = a . S b for
// tangent vectors a, b (S the shape operator), in an orthonormal frame (e1, e2) of the plane
// orthogonal to the vertex normal n: II = L x x' + M (x y' + y x') + N y y'. The sign is that
// of n . X'' for a curve X through the vertex (negative on a sphere with outward normals), so
// an edge normal with N'(0) = -S X'(0) satisfies N'(0) . X'(0) = -n . X''(0).
#include <Eigen/Core>
#include <span>

#include "meshspline/mesh.hpp"

namespace meshspline::biquartic {

struct SecondFundamentalForm {
  Eigen::Vector3d e1, e2;        // orthonormal, orthogonal to the vertex normal
  Eigen::Vector3d coefficients;  // (L, M, N)

  double operator()(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
  // d II(a, a) / d (L, M, N) = (x^2, 2 x y, y^2) with (x, y) the frame coordinates of a.
  Eigen::Vector3d coefficient_gradient(const Eigen::Vector3d& a) const;
};

// Least-squares estimate at vertex v from its one-ring, per neighbour q (offset d, frame
// coordinates (x, y) of its tangent part): the curvature of the circle through q tangent to
// the plane at v, II(u, u) = 2 n . d / |d|^2 along u = (x, y) / |(x, y)|, and the change of
// normal along the chord, S (x, y) = -(n_q - n) in the frame, divided by |d|. Both are exact
// on a sphere (scripts/derivations/biquartic_shape_operator.py). The zero form when every
// neighbour lies at zero planar offset.
SecondFundamentalForm fit_second_fundamental_form(const PolyMesh& mesh,
                                                  std::span<const Eigen::Vector3d> normals,
                                                  VertexId v);

}  // namespace meshspline::biquartic
