#include "render/mesh_patches.hpp"

namespace meshspline::render {
namespace {

// Corners a, b, c, d at (u, v) = (0, 0), (1, 0), (1, 1), (0, 1).
Patch bilinear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
               const Eigen::Vector3d& d, FaceId face) {
  return {BSplineSurface(1, 1, {0, 0, 1, 1}, {0, 0, 1, 1}, 2, 2, {a, d, b, c}), face, {}, {}, {}};
}

}  // namespace

PatchSet mesh_as_patches(const PolygonSoup& soup) {
  PatchSet set;
  set.method = "mesh";
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    const std::vector<VertexId>& face = soup.faces[f];
    const auto corner = [&](std::size_t k) -> const Eigen::Vector3d& {
      return soup.positions[face[k % face.size()].index()];
    };
    if (face.size() == 3) {
      set.patches.push_back(bilinear(corner(0), corner(1), corner(2), corner(2), FaceId(f)));
    } else if (face.size() == 4) {
      set.patches.push_back(bilinear(corner(0), corner(1), corner(2), corner(3), FaceId(f)));
    } else if (face.size() > 4) {
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      for (std::size_t k = 0; k < face.size(); ++k) centre += corner(k);
      centre /= static_cast<double>(face.size());
      for (std::size_t k = 0; k < face.size(); ++k) {
        set.patches.push_back(bilinear(centre, corner(k), corner(k + 1), corner(k + 1), FaceId(f)));
      }
    }
  }
  return set;
}

}  // namespace meshspline::render
