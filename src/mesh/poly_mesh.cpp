#include "meshspline/mesh.hpp"

#include <algorithm>

#include "mesh/soup_edges.hpp"
#include "meshspline/error.hpp"
#include "meshspline/mesh_repair.hpp"

namespace meshspline {
namespace {

[[noreturn]] void fail(const PolygonSoup& soup, const std::string& what) {
  throw InputError(soup.source.string() + ": not a manifold oriented surface: " + what);
}

std::string edge_name(const PolygonSoup& soup, VertexId a, VertexId b) {
  return "edge " + describe_vertex(soup, a) + " - " + describe_vertex(soup, b);
}

void check_no_repeated_vertex(const PolygonSoup& soup) {
  std::vector<VertexId> sorted;
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    sorted = soup.faces[f];
    std::sort(sorted.begin(), sorted.end());
    auto twice = std::adjacent_find(sorted.begin(), sorted.end());
    if (twice != sorted.end()) {
      fail(soup, describe_face(soup, FaceId(f)) + " uses " + describe_vertex(soup, *twice) +
                     " twice (to drop such faces, " + repair_advice(soup) + ")");
    }
  }
}

}  // namespace

PolyMesh PolyMesh::moved(const Eigen::Vector3d& offset) const {
  PolyMesh mesh = *this;
  for (Eigen::Vector3d& p : mesh.positions_) p += offset;
  return mesh;
}

PolyMesh::PolyMesh(const PolygonSoup& soup) {
  check_no_repeated_vertex(soup);

  const std::vector<bool> used = mesh::used_vertices(soup);
  std::vector<VertexId> mesh_vertex(soup.positions.size());
  for (std::size_t v = 0; v < soup.positions.size(); ++v) {
    if (!used[v]) continue;
    mesh_vertex[v] = VertexId(positions_.size());
    positions_.push_back(soup.positions[v]);
    source_vertex_.emplace_back(v);
  }

  // Halfedge of each face corner, numbered edge by edge.
  const std::vector<std::size_t> corner_offset = mesh::corner_offsets(soup);
  const mesh::SoupEdges edges = mesh::soup_edges(soup);
  const std::size_t ne = edges.num_edges();
  std::vector<HalfedgeId> corner_halfedge(corner_offset.back());
  tail_.resize(2 * ne);
  face_.assign(2 * ne, FaceId());
  for (std::size_t e = 0; e < ne; ++e) {
    const mesh::FaceSide& first = edges.side(e, 0);
    if (edges.num_sides(e) > 2) {
      std::string faces;
      for (std::size_t k = 0; k < edges.num_sides(e); ++k) {
        faces += (k ? ", " : "") + describe_face(soup, edges.side(e, k).face);
      }
      fail(soup, edge_name(soup, first.tail, first.head) + " is shared by " +
                     std::to_string(edges.num_sides(e)) + " faces: " + faces);
    }
    if (edges.num_sides(e) == 2 && edges.side(e, 1).tail == first.tail) {
      fail(soup, describe_face(soup, first.face) + " and " +
                     describe_face(soup, edges.side(e, 1).face) + " both run along " +
                     edge_name(soup, first.tail, first.head) +
                     " in the same direction (to orient the faces, " + repair_advice(soup) + ")");
    }
    tail_[2 * e] = mesh_vertex[first.tail.index()];
    tail_[2 * e + 1] = mesh_vertex[first.head.index()];
    for (std::size_t k = 0; k < edges.num_sides(e); ++k) {
      const mesh::FaceSide& side = edges.side(e, k);
      HalfedgeId h(2 * e + k);
      face_[h.index()] = side.face;
      corner_halfedge[corner_offset[side.face.index()] + side.corner] = h;
    }
  }

  next_.assign(2 * ne, HalfedgeId());
  prev_.assign(2 * ne, HalfedgeId());
  face_halfedge_.resize(soup.faces.size());
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    const std::size_t n = soup.faces[f].size();
    for (std::size_t k = 0; k < n; ++k) {
      HalfedgeId h = corner_halfedge[corner_offset[f] + k];
      HalfedgeId g = corner_halfedge[corner_offset[f] + (k + 1) % n];
      next_[h.index()] = g;
      prev_[g.index()] = h;
    }
    face_halfedge_[f] = corner_halfedge[corner_offset[f]];
  }

  // Boundary halfedges: the next one starts where this one ends. A vertex with two outgoing
  // boundary halfedges is where two fans touch.
  vertex_halfedge_.assign(positions_.size(), HalfedgeId());
  for (std::size_t h = 0; h < tail_.size(); ++h) {
    VertexId v = tail_[h];
    if (!face_[h].valid()) {
      if (vertex_halfedge_[v.index()].valid() && is_boundary(vertex_halfedge_[v.index()])) {
        fail(soup, describe_vertex(soup, source_vertex(v)) +
                       " is non-manifold: two boundary fans meet there");
      }
      vertex_halfedge_[v.index()] = HalfedgeId(h);
    } else if (!vertex_halfedge_[v.index()].valid()) {
      vertex_halfedge_[v.index()] = HalfedgeId(h);
    }
  }
  for (std::size_t h = 0; h < tail_.size(); ++h) {
    if (face_[h].valid()) continue;
    HalfedgeId g = vertex_halfedge_[head(HalfedgeId(h)).index()];
    next_[h] = g;
    prev_[g.index()] = HalfedgeId(h);
  }

  // Every vertex must be one fan: turning around it reaches all its outgoing halfedges.
  std::vector<std::size_t> outgoing_count(positions_.size(), 0);
  for (VertexId v : tail_) ++outgoing_count[v.index()];
  for (std::size_t v = 0; v < positions_.size(); ++v) {
    const HalfedgeId start = vertex_halfedge_[v];
    std::size_t turned = 0;
    HalfedgeId h = start;
    do {
      h = rotate(h);
      ++turned;
    } while (h != start && turned <= outgoing_count[v]);
    if (turned != outgoing_count[v]) {
      fail(soup, describe_vertex(soup, source_vertex(VertexId(v))) +
                     " is non-manifold: its faces form more than one fan");
    }
  }

  if (!soup.corner_normals.empty()) {
    corner_normal_.assign(2 * ne, Eigen::Vector3d::Zero());
    for (std::size_t f = 0; f < soup.faces.size(); ++f) {
      for (std::size_t k = 0; k < soup.faces[f].size(); ++k) {
        std::int32_t n = soup.corner_normals[f][k];
        if (n < 0) continue;
        const Eigen::Vector3d& normal = soup.normals[static_cast<std::size_t>(n)];
        if (normal.norm() > 0.0) {
          corner_normal_[corner_halfedge[corner_offset[f] + k].index()] = normal.normalized();
        }
      }
    }
  }
}

bool PolyMesh::is_boundary(EdgeId e) const {
  return is_boundary(halfedge(e)) || is_boundary(opposite(halfedge(e)));
}

bool PolyMesh::is_closed() const {
  return std::none_of(face_.begin(), face_.end(), [](FaceId f) { return !f.valid(); });
}

std::size_t PolyMesh::valence(VertexId v) const {
  return outgoing(v).size();
}

std::size_t PolyMesh::degree(FaceId f) const {
  return face_halfedges(f).size();
}

std::vector<HalfedgeId> PolyMesh::outgoing(VertexId v) const {
  std::vector<HalfedgeId> result;
  HalfedgeId h = halfedge(v);
  do {
    result.push_back(h);
    h = rotate(h);
  } while (h != halfedge(v));
  return result;
}

std::vector<HalfedgeId> PolyMesh::face_halfedges(FaceId f) const {
  std::vector<HalfedgeId> result;
  HalfedgeId h = halfedge(f);
  do {
    result.push_back(h);
    h = next(h);
  } while (h != halfedge(f));
  return result;
}

std::vector<HalfedgeId> PolyMesh::boundary_loops() const {
  std::vector<HalfedgeId> loops;
  std::vector<bool> seen(num_halfedges(), false);
  for (std::size_t i = 0; i < num_halfedges(); ++i) {
    HalfedgeId h(i);
    if (seen[i] || !is_boundary(h)) continue;
    loops.push_back(h);
    do {
      seen[h.index()] = true;
      h = next(h);
    } while (h != loops.back());
  }
  return loops;
}

}  // namespace meshspline
