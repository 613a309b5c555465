#include "meshspline/mesh_repair.hpp"

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>

#include <algorithm>
#include <sstream>

#include "mesh/coincident_vertices.hpp"
#include "mesh/soup_edges.hpp"
#include "meshspline/error.hpp"
#include "meshspline/mesh_report.hpp"

namespace meshspline {
namespace {

struct IndexPoint {  // orient_polygon_soup only copies points; the soup keeps the positions
  std::size_t vertex;
};

// Keeps the soup's side data in step with what orient_polygon_soup does to its polygons.
class OrientationVisitor : public CGAL::Polygon_mesh_processing::Default_orientation_visitor {
 public:
  explicit OrientationVisitor(RepairResult* result) : result_(result) {}
  void polygon_orientation_reversed(std::size_t f) {
    ++result_->reversed_faces;
    auto& normals = result_->soup.corner_normals;
    if (!normals.empty()) std::reverse(normals[f].begin(), normals[f].end());
  }
  void duplicated_vertex(std::size_t original, std::size_t copy) {
    ++result_->split_vertices;
    PolygonSoup& soup = result_->soup;
    soup.positions.resize(std::max(soup.positions.size(), copy + 1));
    soup.positions[copy] = soup.positions[original];
    if (!soup.vertex_lines.empty()) {
      soup.vertex_lines.resize(std::max(soup.vertex_lines.size(), copy + 1));
      soup.vertex_lines[copy] = soup.vertex_lines[original];
    }
  }

 private:
  RepairResult* result_;
};

void merge_coincident(RepairResult& r, double tolerance) {
  PolygonSoup& soup = r.soup;
  const std::vector<VertexId> same_as =
      mesh::coincident_vertices(soup.positions, mesh::used_vertices(soup), tolerance);
  for (std::size_t v = 0; v < same_as.size(); ++v) {
    if (same_as[v] != VertexId(v)) ++r.merged_vertices;
  }
  for (auto& face : soup.faces) {
    for (VertexId& v : face) v = same_as[v.index()];
  }
}

void drop_degenerate(RepairResult& r) {
  PolygonSoup& soup = r.soup;
  std::vector<bool> drop(soup.faces.size(), false);
  for (const DegenerateFace& d : validate(soup).degenerate_faces) drop[d.face.index()] = true;
  std::size_t kept = 0;
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    if (drop[f]) continue;
    if (kept != f) {
      soup.faces[kept] = std::move(soup.faces[f]);
      if (!soup.corner_normals.empty()) {
        soup.corner_normals[kept] = std::move(soup.corner_normals[f]);
      }
      if (!soup.face_lines.empty()) soup.face_lines[kept] = soup.face_lines[f];
    }
    ++kept;
  }
  r.dropped_faces = soup.faces.size() - kept;
  soup.faces.resize(kept);
  if (!soup.corner_normals.empty()) soup.corner_normals.resize(kept);
  if (!soup.face_lines.empty()) soup.face_lines.resize(kept);
  if (kept == 0) throw InputError(soup.source.string() + ": repair: every face is degenerate");
}

void remove_unused_vertices(RepairResult& r) {
  PolygonSoup& soup = r.soup;
  const std::vector<bool> used = mesh::used_vertices(soup);
  std::vector<VertexId> renumbered(soup.positions.size());
  std::size_t kept = 0;
  for (std::size_t v = 0; v < soup.positions.size(); ++v) {
    if (!used[v]) continue;
    renumbered[v] = VertexId(kept);
    soup.positions[kept] = soup.positions[v];
    if (!soup.vertex_lines.empty()) soup.vertex_lines[kept] = soup.vertex_lines[v];
    ++kept;
  }
  r.removed_vertices = soup.positions.size() - kept;
  soup.positions.resize(kept);
  if (!soup.vertex_lines.empty()) soup.vertex_lines.resize(kept);
  for (auto& face : soup.faces) {
    for (VertexId& v : face) v = renumbered[v.index()];
  }
}

void orient(RepairResult& r) {
  PolygonSoup& soup = r.soup;
  std::vector<IndexPoint> points(soup.positions.size());
  for (std::size_t v = 0; v < points.size(); ++v) points[v].vertex = v;
  std::vector<std::vector<std::size_t>> polygons(soup.faces.size());
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    for (VertexId v : soup.faces[f]) polygons[f].push_back(v.index());
  }
  CGAL::Polygon_mesh_processing::orient_polygon_soup(
      points, polygons, CGAL::parameters::visitor(OrientationVisitor(&r)));
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    for (std::size_t k = 0; k < polygons[f].size(); ++k)
      soup.faces[f][k] = VertexId(polygons[f][k]);
  }
}

}  // namespace

RepairResult repair(const PolygonSoup& soup, const RepairOptions& options) {
  RepairResult r;
  r.soup = soup;
  const double diagonal = validate(soup).diagonal;
  merge_coincident(r, options.merge_tolerance * diagonal);
  drop_degenerate(r);
  remove_unused_vertices(r);
  orient(r);

  auto note = [&](std::size_t count, const std::string& what) {
    if (count > 0) r.actions.push_back(std::to_string(count) + " " + what);
  };
  std::ostringstream tolerance;
  tolerance << options.merge_tolerance;
  note(r.merged_vertices,
       "vertices merged into a coinciding vertex (tolerance " + tolerance.str() + " x diagonal)");
  note(r.dropped_faces, "degenerate faces dropped");
  note(r.removed_vertices, "unused vertices removed");
  note(r.reversed_faces, "faces reversed to agree with their neighbours");
  note(r.split_vertices, "vertices duplicated to make the surface manifold and orientable");
  return r;
}

}  // namespace meshspline
