#include "meshspline/curvature_samples.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace meshspline {

double face_size(const PolyMesh& mesh, FaceId f) {
  const std::vector<HalfedgeId> corners = mesh.face_halfedges(f);
  double size = 0;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    for (std::size_t j = i + 1; j < corners.size(); ++j) {
      size = std::max(
          size,
          (mesh.position(mesh.tail(corners[i])) - mesh.position(mesh.tail(corners[j]))).norm());
    }
  }
  return size;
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
