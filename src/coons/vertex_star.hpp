#pragma once
// The local input of the structural-derivative estimation at one mesh vertex (seed 000, Sec. 4),
// independent of the mesh data structure: the vertex, its edge neighbours in counter-clockwise
// order around the outward normal, and the normal if the file prescribes one.
#include <Eigen/Core>
#include <optional>
#include <vector>

namespace meshspline::coons {

struct VertexStar {
  Eigen::Vector3d position;
  // Far end of each incident edge, counter-clockwise around the outward normal. Edge i and
  // edge i+1 (mod n) bound sector i, the corner of one quad patch.
  std::vector<Eigen::Vector3d> neighbours;
  std::optional<Eigen::Vector3d> prescribed_normal;

  int valence() const { return static_cast<int>(neighbours.size()); }
};

}  // namespace meshspline::coons
