#include "hexmesh/hex_mesh.hpp"

#include <Eigen/Dense>

#include "base/decimal.hpp"
#include "meshspline/error.hpp"

namespace meshspline::hexmesh {

std::string describe_hex(const HexMesh& mesh, std::size_t hex) {
  std::string name = "element " + std::to_string(hex);
  if (hex < mesh.element_tags.size()) {
    name += " (file tag " + std::to_string(mesh.element_tags[hex]) + ")";
  }
  return name;
}

void require_positive_corners(const HexMesh& mesh) {
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
    const std::array<int, 8>& hex = mesh.hexes[h];
    for (int node : hex) {
      if (node < 0 || static_cast<std::size_t>(node) >= mesh.nodes.size()) {
        throw InputError(describe_hex(mesh, h) + ": node index " + std::to_string(node) +
                         " out of range");
      }
    }
    // At a corner of the reference cube the trilinear Jacobian's columns are the three edges
    // leaving that corner, each in the direction of increasing reference coordinate.
    for (int a = 0; a < 2; ++a) {
      for (int b = 0; b < 2; ++b) {
        for (int c = 0; c < 2; ++c) {
          auto x = [&](int i, int j, int k) {
            return mesh.nodes[static_cast<std::size_t>(hex[kHexCorner[i + 2 * j + 4 * k]])];
          };
          Eigen::Matrix3d jacobian;
          jacobian.col(0) = x(1, b, c) - x(0, b, c);
          jacobian.col(1) = x(a, 1, c) - x(a, 0, c);
          jacobian.col(2) = x(a, b, 1) - x(a, b, 0);
          if (!(jacobian.determinant() > 0)) {
            throw InputError(describe_hex(mesh, h) + ": inverted or degenerate at vertex " +
                             std::to_string(kHexCorner[a + 2 * b + 4 * c]) +
                             " (trilinear Jacobian determinant " +
                             base::decimal(jacobian.determinant()) + ")");
          }
        }
      }
    }
  }
}

}  // namespace meshspline::hexmesh
