#pragma once
// A high-order hexahedral mesh of Lagrange elements: each element's (p + 1)^3 nodes at the
// reference points (i, j, k) / p of [0, 1]^3, listed in lattice order (i fastest). Writers
// reorder them to their format's numbering.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace meshspline::hexmesh {

struct LagrangeHexMesh {
  int order = 2;
  std::vector<Eigen::Vector3d> nodes;              // shared between elements
  std::vector<std::vector<std::size_t>> elements;  // (order + 1)^3 node indices each
};

// Index of node (i, j, k) in an element of the given order.
inline std::size_t lattice_index(int order, int i, int j, int k) {
  return static_cast<std::size_t>(i + (order + 1) * (j + (order + 1) * k));
}

}  // namespace meshspline::hexmesh
