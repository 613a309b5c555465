#pragma once
// PolyMesh: a manifold, consistently oriented polygon mesh with halfedge connectivity.
// Halfedges 2e and 2e + 1 are the two sides of edge e; a boundary halfedge has no face.
// Faces are counter-clockwise seen from outside, so rotate(h) = opposite(prev(h)) turns
// counter-clockwise around tail(h). The halfedge of a boundary vertex is its outgoing
// boundary halfedge, so a counter-clockwise turn from it visits the fan in order.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "meshspline/ids.hpp"
#include "meshspline/mesh_soup.hpp"

namespace meshspline {

class PolyMesh {
 public:
  // Builds the halfedges of a soup. Vertices no face uses are left out (source_vertex maps
  // back); faces keep their soup numbers. Throws InputError naming the edge, vertex or face
  // when the soup is not a manifold, consistently oriented surface (see validate() for a
  // report that does not throw, and repair() for fixes).
  explicit PolyMesh(const PolygonSoup& soup);

  std::size_t num_vertices() const { return positions_.size(); }
  std::size_t num_faces() const { return face_halfedge_.size(); }
  std::size_t num_edges() const { return tail_.size() / 2; }
  std::size_t num_halfedges() const { return tail_.size(); }

  const Eigen::Vector3d& position(VertexId v) const { return positions_[v.index()]; }
  const std::vector<Eigen::Vector3d>& positions() const { return positions_; }
  VertexId source_vertex(VertexId v) const { return source_vertex_[v.index()]; }

  HalfedgeId next(HalfedgeId h) const { return next_[h.index()]; }
  HalfedgeId prev(HalfedgeId h) const { return prev_[h.index()]; }
  HalfedgeId opposite(HalfedgeId h) const { return HalfedgeId(h.value ^ 1); }
  HalfedgeId rotate(HalfedgeId h) const { return opposite(prev(h)); }
  VertexId tail(HalfedgeId h) const { return tail_[h.index()]; }
  VertexId head(HalfedgeId h) const { return tail_[h.index() ^ 1]; }
  FaceId face(HalfedgeId h) const { return face_[h.index()]; }
  EdgeId edge(HalfedgeId h) const { return EdgeId(h.value / 2); }

  HalfedgeId halfedge(VertexId v) const { return vertex_halfedge_[v.index()]; }
  HalfedgeId halfedge(FaceId f) const { return face_halfedge_[f.index()]; }  // from corner 0
  HalfedgeId halfedge(EdgeId e) const { return HalfedgeId(2 * e.value); }

  bool is_boundary(HalfedgeId h) const { return !face(h).valid(); }
  bool is_boundary(EdgeId e) const;
  bool is_boundary(VertexId v) const { return is_boundary(halfedge(v)); }
  bool is_closed() const;

  std::size_t valence(VertexId v) const;               // number of edges at v
  std::size_t degree(FaceId f) const;                  // number of corners of f
  std::vector<HalfedgeId> outgoing(VertexId v) const;  // counter-clockwise from halfedge(v)
  std::vector<HalfedgeId> face_halfedges(FaceId f) const;
  std::vector<HalfedgeId> boundary_loops() const;  // one boundary halfedge per loop

  // Normal the file gives at the corner tail(h) of face(h), unit length (zero where the file
  // gives none or a zero vector). Only when has_corner_normals().
  // The same mesh (numbering, source vertices, corner normals) with every vertex moved by offset.
  PolyMesh moved(const Eigen::Vector3d& offset) const;

  bool has_corner_normals() const { return !corner_normal_.empty(); }
  const Eigen::Vector3d& corner_normal(HalfedgeId h) const { return corner_normal_[h.index()]; }

 private:
  std::vector<Eigen::Vector3d> positions_;
  std::vector<VertexId> source_vertex_;
  std::vector<VertexId> tail_;
  std::vector<HalfedgeId> next_;
  std::vector<HalfedgeId> prev_;
  std::vector<FaceId> face_;
  std::vector<HalfedgeId> vertex_halfedge_;
  std::vector<HalfedgeId> face_halfedge_;
  std::vector<Eigen::Vector3d> corner_normal_;
};

}  // namespace meshspline
