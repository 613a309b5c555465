#include "meshspline/curvature_samples.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "analysis/bilinear_quad.hpp"

namespace meshspline {

double face_size(const PolyMesh& mesh, FaceId f) {
  std::vector<Eigen::Vector3d> corners;
  for (const HalfedgeId h : mesh.face_halfedges(f)) corners.push_back(mesh.position(mesh.tail(h)));
  return analysis::largest_distance(corners);
}

Percentiles percentiles(std::vector<double> values) {
  if (values.empty()) return {};
  std::sort(values.begin(), values.end());
  const auto at = [&](double p) {
    const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(values.size())));
    return values[std::max<std::size_t>(rank, 1) - 1];
  };
  return {at(0.5), at(0.9), at(0.99), values.back()};
}

}  // namespace meshspline
