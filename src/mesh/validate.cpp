#include <algorithm>
#include <deque>
#include <map>

#include <Eigen/Geometry>

#include "base/decimal.hpp"
#include "mesh/coincident_vertices.hpp"
#include "mesh/corner_normals.hpp"
#include "mesh/soup_edges.hpp"
#include "mesh/vector_area.hpp"
#include "meshspline/error.hpp"
#include "meshspline/mesh_repair.hpp"
#include "meshspline/mesh_report.hpp"

namespace meshspline {
namespace {

void measure_box(const PolygonSoup& soup, const std::vector<bool>& referenced, MeshReport& r) {
  r.bbox_min = Eigen::Vector3d::Constant(INFINITY);
  r.bbox_max = Eigen::Vector3d::Constant(-INFINITY);
  for (std::size_t v = 0; v < soup.positions.size(); ++v) {
    if (!referenced[v]) continue;
    r.bbox_min = r.bbox_min.cwiseMin(soup.positions[v]);
    r.bbox_max = r.bbox_max.cwiseMax(soup.positions[v]);
  }
  r.diagonal = (r.bbox_max - r.bbox_min).norm();
}

std::optional<Degeneracy> degeneracy(const PolygonSoup& soup, FaceId f, double diagonal) {
  std::vector<VertexId> sorted = soup.faces[f.index()];
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
    return Degeneracy::kRepeatedVertex;
  }
  if (0.5 * mesh::vector_area(soup.positions, soup.faces[f.index()]).norm() <=
      kZeroAreaRelTolerance * diagonal * diagonal) {
    return Degeneracy::kZeroArea;
  }
  return std::nullopt;
}

// Corners around a vertex that share a two-face edge belong to one fan; a vertex with more
// than one fan is non-manifold.
std::vector<VertexId> multi_fan_vertices(const PolygonSoup& soup, const mesh::SoupEdges& edges) {
  const std::vector<std::size_t> offset = mesh::corner_offsets(soup);
  auto corner = [&](const mesh::FaceSide& s, VertexId v) {
    std::size_t n = soup.faces[s.face.index()].size();
    std::size_t k = static_cast<std::size_t>(s.corner);
    return offset[s.face.index()] + (s.tail == v ? k : (k + 1) % n);
  };
  mesh::DisjointSets fans(offset.back());
  for (std::size_t e = 0; e < edges.num_edges(); ++e) {
    if (edges.num_sides(e) != 2) continue;
    const mesh::FaceSide& s0 = edges.side(e, 0);
    const mesh::FaceSide& s1 = edges.side(e, 1);
    fans.unite(corner(s0, s0.tail), corner(s1, s0.tail));
    fans.unite(corner(s0, s0.head), corner(s1, s0.head));
  }
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::vector<std::size_t> fan_of(soup.positions.size(), kNone);
  std::vector<bool> flagged(soup.positions.size(), false);
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    for (std::size_t k = 0; k < soup.faces[f].size(); ++k) {
      std::size_t v = soup.faces[f][k].index();
      std::size_t fan = fans.find(offset[f] + k);
      if (fan_of[v] == kNone) fan_of[v] = fan;
      if (fan_of[v] != fan) flagged[v] = true;
    }
  }
  std::vector<VertexId> result;
  for (std::size_t v = 0; v < flagged.size(); ++v) {
    if (flagged[v]) result.emplace_back(v);
  }
  return result;
}

// Breadth-first over faces across two-face edges, flipping a neighbour when it runs along the
// shared edge in the same direction; orientable when no face must be both flipped and not.
bool is_orientable(const PolygonSoup& soup, const mesh::SoupEdges& edges) {
  std::vector<std::vector<std::pair<std::size_t, bool>>> neighbours(soup.faces.size());
  for (std::size_t e = 0; e < edges.num_edges(); ++e) {
    if (edges.num_sides(e) != 2) continue;
    const mesh::FaceSide& s0 = edges.side(e, 0);
    const mesh::FaceSide& s1 = edges.side(e, 1);
    bool same = s0.tail == s1.tail;
    neighbours[s0.face.index()].push_back({s1.face.index(), same});
    neighbours[s1.face.index()].push_back({s0.face.index(), same});
  }
  std::vector<int> flip(soup.faces.size(), -1);
  for (std::size_t seed = 0; seed < soup.faces.size(); ++seed) {
    if (flip[seed] >= 0) continue;
    flip[seed] = 0;
    std::deque<std::size_t> queue{seed};
    while (!queue.empty()) {
      std::size_t f = queue.front();
      queue.pop_front();
      for (auto [g, same] : neighbours[f]) {
        int wanted = flip[f] ^ static_cast<int>(same);
        if (flip[g] < 0) {
          flip[g] = wanted;
          queue.push_back(g);
        } else if (flip[g] != wanted) {
          return false;
        }
      }
    }
  }
  return true;
}

std::size_t count_roots(mesh::DisjointSets& sets, const std::vector<bool>& members) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < members.size(); ++i) {
    if (members[i] && sets.find(i) == i) ++count;
  }
  return count;
}

// The pairs of faces with the same corners in opposite orders (any starting corner).
std::vector<BackToBackFaces> back_to_back_faces(const PolygonSoup& soup) {
  std::vector<BackToBackFaces> pairs;
  std::map<std::vector<VertexId>, std::vector<FaceId>> by_corners;
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    std::vector<VertexId> key = soup.faces[f];
    std::sort(key.begin(), key.end());
    std::vector<FaceId>& same = by_corners[key];
    const std::vector<VertexId>& face = soup.faces[f];
    for (const FaceId g : same) {
      std::vector<VertexId> back = soup.faces[g.index()];
      std::reverse(back.begin(), back.end());
      for (std::size_t k = 0; k < back.size(); ++k) {
        std::rotate(back.begin(), back.begin() + 1, back.end());
        if (back == face) {
          pairs.push_back({g, FaceId(f)});
          break;
        }
      }
    }
    same.push_back(FaceId(f));
  }
  return pairs;
}

}  // namespace

MeshReport validate(const PolygonSoup& soup) {
  MeshReport r;
  const std::size_t nv = soup.positions.size();
  r.vertices_in_file = nv;
  r.faces = soup.faces.size();

  const std::vector<bool> referenced = mesh::used_vertices(soup);
  mesh::DisjointSets components(nv);
  for (const auto& face : soup.faces) {
    ++r.face_sizes[face.size()];
    for (VertexId v : face) components.unite(face[0].index(), v.index());
  }
  for (std::size_t v = 0; v < nv; ++v) {
    if (referenced[v]) {
      ++r.vertices;
    } else {
      r.isolated_vertices.emplace_back(v);
    }
  }
  r.connected_components = count_roots(components, referenced);
  measure_box(soup, referenced, r);

  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    if (auto reason = degeneracy(soup, FaceId(f), r.diagonal)) {
      r.degenerate_faces.push_back({FaceId(f), *reason});
      continue;
    }
    const auto& face = soup.faces[f];
    const auto at = [&](std::size_t k) -> const Eigen::Vector3d& {
      return soup.positions[face[k % face.size()].index()];
    };
    const Eigen::Vector3d area = mesh::vector_area(soup.positions, face);
    for (std::size_t k = 0; k < face.size(); ++k) {
      if (mesh::is_reflex_corner(at(k + face.size() - 1), at(k), at(k + 1), area)) {
        r.reflex_corners.push_back({FaceId(f), face[k]});
      }
    }
  }

  const mesh::SoupEdges edges = mesh::soup_edges(soup);
  r.edges = edges.num_edges();
  std::vector<std::size_t> valence(nv, 0);
  std::vector<bool> on_boundary(nv, false);
  mesh::DisjointSets loops(nv);
  for (std::size_t e = 0; e < edges.num_edges(); ++e) {
    const mesh::FaceSide& first = edges.side(e, 0);
    ++valence[first.tail.index()];
    ++valence[first.head.index()];
    if (edges.num_sides(e) == 1) {
      ++r.boundary_edges;
      r.boundary.push_back({first.tail, first.head, first.face});
      on_boundary[first.tail.index()] = on_boundary[first.head.index()] = true;
      loops.unite(first.tail.index(), first.head.index());
    } else if (edges.num_sides(e) == 2) {
      const mesh::FaceSide& second = edges.side(e, 1);
      if (second.tail == first.tail) {
        r.orientation_conflicts.push_back({first.tail, first.head, first.face, second.face});
      }
    } else {
      NonManifoldEdge bad{first.tail, first.head, {}};
      for (std::size_t k = 0; k < edges.num_sides(e); ++k) {
        bad.faces.push_back(edges.side(e, k).face);
      }
      r.nonmanifold_edges.push_back(std::move(bad));
    }
  }
  r.boundary_loops = count_roots(loops, on_boundary);
  r.valence_min = r.vertices ? static_cast<std::size_t>(-1) : 0;
  for (std::size_t v = 0; v < nv; ++v) {
    if (!referenced[v]) continue;
    ++r.valences[valence[v]];
    if (valence[v] == 2 && !on_boundary[v]) r.interior_valence2_vertices.emplace_back(v);
    r.valence_min = std::min(r.valence_min, valence[v]);
    r.valence_max = std::max(r.valence_max, valence[v]);
  }

  r.nonmanifold_vertices = multi_fan_vertices(soup, edges);
  r.back_to_back_faces = back_to_back_faces(soup);
  r.closed = r.boundary_edges == 0;
  r.manifold = r.nonmanifold_edges.empty() && r.nonmanifold_vertices.empty();
  r.oriented = r.orientation_conflicts.empty();
  r.orientable = r.manifold && is_orientable(soup, edges);
  r.euler = static_cast<long>(r.vertices) - static_cast<long>(r.edges) + static_cast<long>(r.faces);
  const long twice_genus = 2 * static_cast<long>(r.connected_components) - r.euler;
  if (r.closed && r.manifold && r.orientable && twice_genus % 2 == 0) r.genus = twice_genus / 2;

  const std::vector<VertexId> same_as = mesh::coincident_vertices(
      soup.positions, referenced, kDuplicateVertexRelTolerance * r.diagonal);
  for (std::size_t v = 0; v < nv; ++v) {
    if (same_as[v] != VertexId(v)) r.duplicate_vertices.push_back({VertexId(v), same_as[v]});
  }

  if (!soup.corner_normals.empty()) {
    std::vector<mesh::CornerNormal> corners;
    for (std::size_t f = 0; f < soup.faces.size(); ++f) {
      for (std::size_t k = 0; k < soup.faces[f].size(); ++k) {
        std::int32_t n = soup.corner_normals[f][k];
        if (n >= 0) corners.push_back({soup.faces[f][k].index(), soup.normals[n]});
      }
    }
    r.file_normals = mesh::average_corner_normals(nv, corners).agreement;
  }
  return r;
}

void require_no_zero_length_edges(const PolygonSoup& soup) {
  MeshReport extent;
  measure_box(soup, mesh::used_vertices(soup), extent);
  const double tolerance = kDuplicateVertexRelTolerance * extent.diagonal;
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    const std::vector<VertexId>& face = soup.faces[f];
    for (std::size_t k = 0; k < face.size(); ++k) {
      const VertexId a = face[k], b = face[(k + 1) % face.size()];
      const Eigen::Vector3d& p = soup.positions[a.index()];
      const double length = (p - soup.positions[b.index()]).norm();
      if (a == b || length > tolerance) continue;
      // std::string first: GCC 12 at -O3 warns (-Wrestrict, a false positive) on "(" + string&&.
      const std::string at = std::string("(") + base::decimal(p.x()) + ", " + base::decimal(p.y()) +
                             ", " + base::decimal(p.z()) + ")";
      throw InputError(
          (soup.source.empty() ? std::string("mesh") : soup.source.string()) + ": " +
          describe_face(soup, FaceId(f)) + " has an edge of zero length: " +
          describe_vertex(soup, a) + " and " + describe_vertex(soup, b) + " (counted from 0) are " +
          (length == 0 ? "both at " + at
                       : base::decimal(length) + " apart at " + at + ", within " +
                             base::decimal(kDuplicateVertexRelTolerance) +
                             " of the bounding-box diagonal " + base::decimal(extent.diagonal)) +
          "; to merge them, " + repair_advice(soup));
    }
  }
}

}  // namespace meshspline
