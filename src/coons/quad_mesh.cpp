#include "coons/quad_mesh.hpp"

#include <sstream>
#include <string>

#include "mesh/corner_normals.hpp"
#include "meshspline/error.hpp"
#include "meshspline/mesh_repair.hpp"
#include "meshspline/mesh_report.hpp"

namespace meshspline::coons {
namespace {

constexpr const char* kOpenAlternative =
    "; the Coons methods (g2, g1) need a closed mesh: use --method biquartic (quads, open or "
    "closed) or --method ct for a height field or scattered points";

std::string repair_alternative(const PolygonSoup& soup) {
  return "; to repair it, " + repair_advice(soup) + "; or use --method ct on its vertices";
}

std::string where(const PolygonSoup& soup) {
  return soup.source.empty() ? std::string("mesh: ") : soup.source.string() + ": ";
}

// The input face a quad is part of, or the flipped triangle where it is part of none.
std::string source_face_name(const QuadMesh& quads, FaceId f) {
  const FaceId face = quads.source_face[f.index()];
  return face.valid() ? "mesh face " + std::to_string(face.index()) + " (0-based)"
                      : std::string("a triangle made by flipping a cap's edge");
}

}  // namespace

void validate_coons_input(const PolygonSoup& soup) {
  const MeshReport report = validate(soup);
  if (!report.nonmanifold_edges.empty()) {
    const NonManifoldEdge& e = report.nonmanifold_edges.front();
    throw InputError(where(soup) + "not manifold: the edge from " + describe_vertex(soup, e.a) +
                     " to " + describe_vertex(soup, e.b) + " is in " +
                     std::to_string(e.faces.size()) + " faces (" +
                     std::to_string(report.nonmanifold_edges.size()) + " such edges)" +
                     repair_alternative(soup));
  }
  if (!report.nonmanifold_vertices.empty()) {
    throw InputError(where(soup) + "not manifold at " +
                     describe_vertex(soup, report.nonmanifold_vertices.front()) +
                     " (its faces form more than one fan)" + repair_alternative(soup));
  }
  if (!report.orientation_conflicts.empty()) {
    const OrientationConflict& c = report.orientation_conflicts.front();
    throw InputError(where(soup) + "not consistently oriented: " + describe_face(soup, c.first) +
                     " and " + describe_face(soup, c.second) + " traverse the edge from " +
                     describe_vertex(soup, c.a) + " to " + describe_vertex(soup, c.b) +
                     " in the same direction" + repair_alternative(soup));
  }
  if (!report.degenerate_faces.empty()) {
    const DegenerateFace& d = report.degenerate_faces.front();
    throw InputError(
        where(soup) + describe_face(soup, d.face) +
        (d.reason == Degeneracy::kRepeatedVertex ? " repeats a vertex" : " has zero area") + " (" +
        std::to_string(report.degenerate_faces.size()) + " degenerate faces)" +
        repair_alternative(soup));
  }
  if (!report.closed) {
    throw InputError(where(soup) + "open: " + std::to_string(report.boundary_edges) +
                     " boundary edges in " + std::to_string(report.boundary_loops) + " loops" +
                     kOpenAlternative);
  }
  if (!report.back_to_back_faces.empty()) {
    const BackToBackFaces& pair = report.back_to_back_faces.front();
    throw InputError(where(soup) + describe_face(soup, pair.first) + " and " +
                     describe_face(soup, pair.second) +
                     " are back to back (the same corners in opposite orders): the mesh encloses "
                     "no volume there, and the closed surfaces of the Coons methods cannot pass "
                     "through both sides (their corners have two edges each); give the part a "
                     "thickness, or build one side alone with --method biquartic");
  }
}

std::string describe_quad_vertex(const QuadMesh& quads, VertexId v) {
  const VertexId source = quads.source_vertex[v.index()];
  if (source.valid()) return "mesh vertex " + std::to_string(source.index()) + " (0-based)";
  const Eigen::Vector3d p = quads.mesh.position(v);
  std::ostringstream out;
  out << "the vertex the quadrangulation added at (" << p.x() << ", " << p.y() << ", " << p.z()
      << ")";
  for (const HalfedgeId h : quads.mesh.outgoing(v)) {
    if (quads.mesh.is_boundary(h)) continue;
    out << " in " << source_face_name(quads, quads.mesh.face(h));
    break;
  }
  return out.str();
}

std::string describe_quad_face(const QuadMesh& quads, FaceId f) {
  return "the quad the quadrangulation made in " + source_face_name(quads, f);
}

void validate_valences(const QuadMesh& quads) {
  const PolyMesh& mesh = quads.mesh;
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v) {
    const std::size_t valence = mesh.valence(VertexId(v));
    if (valence >= 3) continue;
    throw InputError(describe_quad_vertex(quads, VertexId(v)) + " has valence " +
                     std::to_string(valence) +
                     " after the T-corner splits (its facets share both its edges and cannot be "
                     "split at it); the Coons methods need 3 or more edges at every vertex (repair "
                     "does not change that); use --method ct on its vertices");
  }
}

std::vector<std::optional<Eigen::Vector3d>> prescribed_normals(const PolyMesh& mesh) {
  std::vector<std::optional<Eigen::Vector3d>> normals(mesh.num_vertices());
  if (!mesh.has_corner_normals()) return normals;
  std::vector<mesh::CornerNormal> corners;
  for (std::size_t h = 0; h < mesh.num_halfedges(); ++h) {
    if (!mesh.is_boundary(HalfedgeId(h)))
      corners.push_back({mesh.tail(HalfedgeId(h)).index(), mesh.corner_normal(HalfedgeId(h))});
  }
  const mesh::AveragedNormals averaged = mesh::average_corner_normals(mesh.num_vertices(), corners);
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v) {
    if (averaged.normals[v].norm() > 0.0) normals[v] = averaged.normals[v];
  }
  return normals;
}

std::vector<int> outgoing_index(const PolyMesh& mesh) {
  std::vector<int> index(mesh.num_halfedges(), -1);
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v) {
    const std::vector<HalfedgeId> out = mesh.outgoing(VertexId(v));
    for (std::size_t i = 0; i < out.size(); ++i) index[out[i].index()] = static_cast<int>(i);
  }
  return index;
}

std::vector<VertexStar> vertex_stars(const QuadMesh& quads) {
  const PolyMesh& mesh = quads.mesh;
  std::vector<VertexStar> stars(mesh.num_vertices());
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v) {
    VertexStar& star = stars[v];
    star.position = mesh.position(VertexId(v));
    for (const HalfedgeId h : mesh.outgoing(VertexId(v)))
      star.neighbours.push_back(mesh.position(mesh.head(h)));
    star.prescribed_normal = quads.normals[v];
  }
  return stars;
}

}  // namespace meshspline::coons
