#pragma once
// Averaging the normals a file gives per face corner into one per vertex, shared by
// validate() (on the soup) and vertex_normals() (on a PolyMesh).
#include <cstddef>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "meshspline/mesh_report.hpp"

namespace meshspline::mesh {

struct CornerNormal {
  std::size_t vertex;
  Eigen::Vector3d normal;  // as given; zero vectors are skipped
};

struct AveragedNormals {
  std::vector<Eigen::Vector3d> normals;  // unit; zero where a vertex has no corner normal
  CornerNormalAgreement agreement;
};

AveragedNormals average_corner_normals(std::size_t num_vertices,
                                       const std::vector<CornerNormal>& corners);

}  // namespace meshspline::mesh
