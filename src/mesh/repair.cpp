#include "meshspline/mesh_repair.hpp"

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>

#include <algorithm>
#include <optional>
#include <sstream>
#include <utility>

#include "base/decimal.hpp"
#include "mesh/coincident_vertices.hpp"
#include "mesh/soup_edges.hpp"
#include "mesh/unused_vertices.hpp"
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

// The corners of a zero-area face F other than the ends a, b of its longest side, in the order
// F runs from b back to a, when they lie inside the segment a-b in that order (a sliver left by a
// triangulation, or a T-junction filled with a flat face); empty otherwise.
std::vector<std::size_t> corners_on_longest_side(const PolygonSoup& soup,
                                                 const std::vector<VertexId>& face) {
  const std::size_t n = face.size();
  const auto at = [&](std::size_t k) -> const Eigen::Vector3d& {
    return soup.positions[face[k % n].index()];
  };
  std::size_t longest = 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((at(k + 1) - at(k)).squaredNorm() > (at(longest + 1) - at(longest)).squaredNorm())
      longest = k;
  }
  const Eigen::Vector3d a = at(longest), ab = at(longest + 1) - a;
  std::vector<std::size_t> path;  // corners longest + 2, ..., longest + n - 1
  double previous = 1.0;
  for (std::size_t k = longest + 2; k < longest + n; ++k) {
    const double t = (at(k) - a).dot(ab) / ab.squaredNorm();
    if (!(t > 0.0 && t < previous)) return {};
    previous = t;
    path.push_back(k % n);
  }
  return path;
}

// Removes zero-area face f by putting its corners on its longest side a -> b into the face
// across that side, between a and b in the order that face runs; false (nothing changed) when
// the corners are not on that side, no single other face has the side, or that face already
// uses one of the corners.
bool fold_into_neighbour(PolygonSoup& soup, std::size_t f, const std::vector<bool>& dropped) {
  const std::vector<VertexId>& face = soup.faces[f];
  const std::vector<std::size_t> path = corners_on_longest_side(soup, face);
  if (path.empty()) return false;
  const std::size_t n = face.size();
  const VertexId a = face[(path.front() + n - 2) % n], b = face[(path.front() + n - 1) % n];
  std::optional<std::pair<std::size_t, std::size_t>> across;  // face, corner where the side starts
  for (std::size_t g = 0; g < soup.faces.size(); ++g) {
    if (g == f || dropped[g]) continue;
    const std::vector<VertexId>& other = soup.faces[g];
    for (std::size_t k = 0; k < other.size(); ++k) {
      const VertexId tail = other[k], head = other[(k + 1) % other.size()];
      if (!((tail == a && head == b) || (tail == b && head == a))) continue;
      if (across) return false;
      across = {{g, k}};
    }
  }
  if (!across) return false;
  auto& [g, k] = *across;
  std::vector<VertexId>& other = soup.faces[g];
  for (std::size_t c : path) {
    if (std::find(other.begin(), other.end(), face[c]) != other.end()) return false;
  }
  // F runs b -> path -> a; the face across runs a -> b (orientations disagree) or b -> a.
  std::vector<std::size_t> inserted = path;
  if (other[k] == a) std::reverse(inserted.begin(), inserted.end());
  const auto position = static_cast<std::ptrdiff_t>(k + 1);
  for (auto c = inserted.rbegin(); c != inserted.rend(); ++c) {
    other.insert(other.begin() + position, face[*c]);
    if (!soup.corner_normals.empty()) {
      auto& normals = soup.corner_normals[g];
      normals.insert(normals.begin() + position, soup.corner_normals[f][*c]);
    }
  }
  return true;
}

// Zero-area faces are folded into a neighbour where they can be (the surface stays closed);
// those left and faces that repeat a vertex are dropped.
void remove_degenerate(RepairResult& r) {
  PolygonSoup& soup = r.soup;
  std::vector<bool> drop(soup.faces.size(), false);
  for (const DegenerateFace& d : validate(soup).degenerate_faces) {
    if (d.reason == Degeneracy::kZeroArea && fold_into_neighbour(soup, d.face.index(), drop))
      ++r.folded_faces;
    else
      ++r.dropped_faces;
    drop[d.face.index()] = true;
  }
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
  soup.faces.resize(kept);
  if (!soup.corner_normals.empty()) soup.corner_normals.resize(kept);
  if (!soup.face_lines.empty()) soup.face_lines.resize(kept);
  if (kept == 0) throw InputError(soup.source.string() + ": repair: every face is degenerate");
}

void remove_unused_vertices(RepairResult& r) {
  const std::size_t before = r.soup.positions.size();
  r.soup = mesh::without_unused_vertices(std::move(r.soup));
  r.removed_vertices = before - r.soup.positions.size();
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
  if (!(options.merge_tolerance >= 0.0 && options.merge_tolerance < 1.0))
    throw InputError(
        "--merge-tolerance must be a number from 0 to below 1 (a fraction of the "
        "bounding-box diagonal), not " +
        base::decimal(options.merge_tolerance));
  RepairResult r;
  r.soup = soup;
  const double diagonal = validate(soup).diagonal;
  merge_coincident(r, options.merge_tolerance * diagonal);
  remove_degenerate(r);
  remove_unused_vertices(r);
  orient(r);

  auto note = [&](std::size_t count, const std::string& verb, const std::string& what) {
    if (count > 0) r.actions.push_back(verb + " " + std::to_string(count) + " " + what);
  };
  std::ostringstream tolerance;
  tolerance << options.merge_tolerance;
  note(r.merged_vertices, "merged",
       "coincident vertices (within " + tolerance.str() + " x diagonal)");
  note(r.folded_faces, "removed",
       "zero-area faces, their corners put into the face across their longest side");
  note(r.dropped_faces, "removed", "degenerate faces");
  note(r.removed_vertices, "removed", "unused vertices");
  note(r.reversed_faces, "reversed", "faces to agree with their neighbours");
  note(r.split_vertices, "split", "vertices to make the surface manifold and orientable");
  return r;
}

std::string repair_advice(const PolygonSoup& soup) {
  std::filesystem::path repaired = "REPAIRED.obj";
  std::string input = "MESH";
  if (!soup.source.empty()) {
    input = soup.source.string();
    repaired = soup.source;
    repaired.replace_filename(soup.source.stem().string() + "_repaired.obj");
  }
  return "run `meshspline repair " + input + " -o " + repaired.string() +
         "`, or build with --repair";
}

}  // namespace meshspline
