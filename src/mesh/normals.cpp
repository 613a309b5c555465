#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "mesh/corner_normals.hpp"
#include "meshspline/mesh_normals.hpp"

namespace meshspline {
namespace mesh {

AveragedNormals average_corner_normals(std::size_t num_vertices,
                                       const std::vector<CornerNormal>& corners) {
  AveragedNormals result;
  result.normals.assign(num_vertices, Eigen::Vector3d::Zero());
  for (const CornerNormal& c : corners) {
    if (c.normal.norm() > 0.0) result.normals[c.vertex] += c.normal.normalized();
  }
  for (Eigen::Vector3d& n : result.normals) {
    if (n.norm() > 0.0) {
      n.normalize();
      ++result.agreement.vertices_with_normals;
    }
  }
  std::vector<double> max_angle(num_vertices, 0.0);
  for (const CornerNormal& c : corners) {
    const Eigen::Vector3d& mean = result.normals[c.vertex];
    if (c.normal.norm() == 0.0 || mean.norm() == 0.0) continue;
    double angle =
        std::atan2(c.normal.normalized().cross(mean).norm(), c.normal.normalized().dot(mean)) *
        180.0 / std::numbers::pi;
    max_angle[c.vertex] = std::max(max_angle[c.vertex], angle);
  }
  for (double a : max_angle) {
    if (a > kNormalAgreementDegrees) ++result.agreement.disagreeing_vertices;
    result.agreement.max_angle_degrees = std::max(result.agreement.max_angle_degrees, a);
  }
  return result;
}

}  // namespace mesh

namespace {

// The unit sum of the Newell area vectors of the faces around v (zero if they cancel): the
// normal where the Sec. 4 sum vanishes, as at a vertex of valence 2 whose two edges are collinear.
Eigen::Vector3d face_area_normal(const PolyMesh& mesh, VertexId v) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const HalfedgeId out : mesh.outgoing(v)) {
    if (mesh.is_boundary(out)) continue;
    for (const HalfedgeId h : mesh.face_halfedges(mesh.face(out)))
      sum += mesh.position(mesh.tail(h)).cross(mesh.position(mesh.head(h)));
  }
  return sum.normalized();
}

}  // namespace

// Seed 000, Sec. 4 ("Structural derivatives"): for a vertex v with neighbours
// v_0, ..., v_{nn-1} anti-clockwise, N = [[ sum_{i=0}^{nn-1} (v_i - v) x (v_{(i+1) mod nn} - v) ]]
// with [[x]] = x / |x|. Consecutive neighbours a = head(h), b = head(rotate(h)) span the face
// of h; at a boundary vertex the outgoing boundary halfedge has no face and its pair is left out.
std::vector<Eigen::Vector3d> estimated_vertex_normals(const PolyMesh& mesh) {
  std::vector<Eigen::Vector3d> normals(mesh.num_vertices());
  for (std::size_t i = 0; i < mesh.num_vertices(); ++i) {
    const VertexId v(i);
    const Eigen::Vector3d& p = mesh.position(v);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (HalfedgeId h : mesh.outgoing(v)) {
      if (mesh.is_boundary(h)) continue;
      sum += (mesh.position(mesh.head(h)) - p).cross(mesh.position(mesh.head(mesh.rotate(h))) - p);
    }
    normals[i] = sum.norm() > 0.0 ? sum.normalized() : face_area_normal(mesh, v);
  }
  return normals;
}

VertexNormals vertex_normals(const PolyMesh& mesh) {
  VertexNormals result;
  if (!mesh.has_corner_normals()) {
    result.normals = estimated_vertex_normals(mesh);
    result.estimated = mesh.num_vertices();
    return result;
  }
  std::vector<mesh::CornerNormal> corners;
  corners.reserve(mesh.num_halfedges());
  for (std::size_t h = 0; h < mesh.num_halfedges(); ++h) {
    if (!mesh.is_boundary(HalfedgeId(h))) {
      corners.push_back({mesh.tail(HalfedgeId(h)).index(), mesh.corner_normal(HalfedgeId(h))});
    }
  }
  mesh::AveragedNormals averaged = mesh::average_corner_normals(mesh.num_vertices(), corners);
  result.agreement = averaged.agreement;
  result.normals = std::move(averaged.normals);
  result.source = NormalSource::kFile;
  if (result.agreement.vertices_with_normals < mesh.num_vertices()) {
    const std::vector<Eigen::Vector3d> estimated = estimated_vertex_normals(mesh);
    for (std::size_t v = 0; v < mesh.num_vertices(); ++v) {
      if (result.normals[v].norm() == 0.0) {
        result.normals[v] = estimated[v];
        ++result.estimated;
      }
    }
    result.source = NormalSource::kFileAndEstimated;
  }
  return result;
}

}  // namespace meshspline
