#pragma once
// Validity of curved hexes for FEM: the Jacobian determinant of the exact transfinite map at
// each element's Lagrange nodes and Gauss points, and the scaled Jacobian
//   det J / (|X_1| |X_2| |X_3|)   (1 for a cube, <= 0 for a folded element).
#include <span>
#include <vector>

#include <Eigen/Core>

#include "hexmesh/lagrange_hex_mesh.hpp"
#include "hexmesh/transfinite_hex.hpp"

namespace meshspline::hexmesh {

struct JacobianSample {
  std::size_t element = 0;
  Eigen::Vector3d reference = Eigen::Vector3d::Zero();  // point of [0, 1]^3
  bool gauss_point = false;                             // else a Lagrange node
  double determinant = 0;
  double scaled = 0;
};

struct JacobianReport {
  int samples = 0;
  JacobianSample worst;                     // least scaled Jacobian
  std::vector<JacobianSample> nonpositive;  // every sample with det J <= 0
};

// Samples: the (order + 1)^3 nodes (i, j, k) / order and the (order + 1)^3 Gauss-Legendre
// points of every element.
JacobianReport check_jacobians(std::span<const TransfiniteHex> elements, int order);

// The same samples on the written elements: the Jacobian of each element's Lagrange
// interpolant of its nodes (what an FEM code sees).
JacobianReport check_jacobians(const LagrangeHexMesh& mesh);

// The n Gauss-Legendre points on [0, 1], increasing: spline::gauss_legendre's nodes mapped
// from [-1, 1].
std::vector<double> gauss_legendre_points(int n);

}  // namespace meshspline::hexmesh
