#include "mesh/vector_area.hpp"

#include <Eigen/Geometry>

namespace meshspline::mesh {

Eigen::Vector3d vector_area(const PolyMesh& mesh, FaceId f) {
  const std::vector<HalfedgeId> hs = mesh.face_halfedges(f);
  const Eigen::Vector3d& origin = mesh.position(mesh.tail(hs.front()));
  Eigen::Vector3d area = Eigen::Vector3d::Zero();
  for (const HalfedgeId h : hs)
    area += (mesh.position(mesh.tail(h)) - origin).cross(mesh.position(mesh.head(h)) - origin);
  return area;
}

Eigen::Vector3d vector_area(std::span<const Eigen::Vector3d> positions,
                            std::span<const VertexId> face) {
  const Eigen::Vector3d& origin = positions[face[0].index()];
  Eigen::Vector3d area = Eigen::Vector3d::Zero();
  for (std::size_t k = 1; k + 1 < face.size(); ++k)
    area += (positions[face[k].index()] - origin).cross(positions[face[k + 1].index()] - origin);
  return area;
}

bool is_reflex_corner(const Eigen::Vector3d& previous, const Eigen::Vector3d& corner,
                      const Eigen::Vector3d& next, const Eigen::Vector3d& area) {
  return (next - corner).cross(previous - corner).dot(area) < 0.0;
}

}  // namespace meshspline::mesh
