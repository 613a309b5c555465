// meshspline info MESH [--json OUT] [--repair]: what the mesh file holds and what is wrong
// with it. A file that cannot be read is an error; a mesh that is open, non-manifold or
// degenerate is reported, not refused.
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "base/atomic_file.hpp"
#include "commands.hpp"
#include "meshspline/error.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/mesh_repair.hpp"
#include "meshspline/mesh_report.hpp"
#include "meshspline/mesh_soup.hpp"
#include "repair_lines.hpp"

namespace meshspline::cli {
namespace {

constexpr std::size_t kListed = 10;  // problems listed by element, per kind

struct InfoOptions {
  std::string mesh;
  std::string json;
  bool repair = false;
  double merge_tolerance = kMergeRelTolerance;
};

template <class Range, class ToJson>
nlohmann::json first_few(const Range& items, ToJson to_json) {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = 0; i < items.size() && i < kListed; ++i) list.push_back(to_json(items[i]));
  return list;
}

template <class Map>
nlohmann::json histogram(const Map& map) {
  nlohmann::json h = nlohmann::json::object();
  for (const auto& [key, count] : map) h[std::to_string(key)] = count;
  return h;
}

// {"face": 3, "line": 12}: an element and, where the file has it, its line.
nlohmann::json element_json(const char* kind, std::uint32_t index,
                            const std::vector<std::int32_t>& lines) {
  nlohmann::json j{{kind, index}};
  if (index < lines.size()) j["line"] = lines[index];
  return j;
}

nlohmann::json report_json(const PolygonSoup& soup, const MeshReport& r) {
  nlohmann::json j;
  j["vertices"] = r.vertices;
  j["vertices_in_file"] = r.vertices_in_file;
  j["faces"] = r.faces;
  j["edges"] = r.edges;
  j["boundary_edges"] = r.boundary_edges;
  j["boundary_loops"] = r.boundary_loops;
  j["connected_components"] = r.connected_components;
  j["closed"] = r.closed;
  j["manifold"] = r.manifold;
  j["oriented"] = r.oriented;
  j["orientable"] = r.orientable;
  j["euler"] = r.euler;
  j["genus"] = r.genus ? nlohmann::json(*r.genus) : nlohmann::json(nullptr);
  j["face_sizes"] = histogram(r.face_sizes);
  j["valences"] = histogram(r.valences);
  j["valence_min"] = r.valence_min;
  j["valence_max"] = r.valence_max;
  j["degenerate_faces"] = r.degenerate_faces.size();
  j["reflex_corners"] = r.reflex_corners.size();
  j["duplicate_vertices"] = r.duplicate_vertices.size();
  j["isolated_vertices"] = r.isolated_vertices.size();
  j["nonmanifold_edges"] = r.nonmanifold_edges.size();
  j["nonmanifold_vertices"] = r.nonmanifold_vertices.size();
  j["orientation_conflicts"] = r.orientation_conflicts.size();
  j["back_to_back_faces"] = r.back_to_back_faces.size();
  j["interior_valence2_vertices"] = r.interior_valence2_vertices.size();
  j["dangling_normal_corners"] = soup.dangling_normal_corners;
  j["continued_faces"] = soup.continued_faces.size();
  j["bbox"] = {{"min", {r.bbox_min.x(), r.bbox_min.y(), r.bbox_min.z()}},
               {"max", {r.bbox_max.x(), r.bbox_max.y(), r.bbox_max.z()}}};
  j["diagonal"] = r.diagonal;
  if (r.file_normals) {
    j["normals"] = {{"source", "file"},
                    {"vertices_with_normals", r.file_normals->vertices_with_normals},
                    {"disagreeing_vertices", r.file_normals->disagreeing_vertices},
                    {"max_angle_degrees", r.file_normals->max_angle_degrees}};
  } else {
    j["normals"] = {{"source", "estimated"}};
  }

  nlohmann::json& d = j["details"];
  d["nonmanifold_edges"] = first_few(r.nonmanifold_edges, [](const NonManifoldEdge& e) {
    nlohmann::json faces = nlohmann::json::array();
    for (FaceId f : e.faces) faces.push_back(f.value);
    return nlohmann::json{{"vertices", {e.a.value, e.b.value}}, {"faces", faces}};
  });
  d["nonmanifold_vertices"] =
      first_few(r.nonmanifold_vertices, [](VertexId v) { return nlohmann::json(v.value); });
  d["orientation_conflicts"] = first_few(r.orientation_conflicts, [](const OrientationConflict& c) {
    return nlohmann::json{{"vertices", {c.a.value, c.b.value}},
                          {"faces", {c.first.value, c.second.value}}};
  });
  d["back_to_back_faces"] = first_few(r.back_to_back_faces, [](const BackToBackFaces& p) {
    return nlohmann::json{{"faces", {p.first.value, p.second.value}}};
  });
  d["degenerate_faces"] = first_few(r.degenerate_faces, [](const DegenerateFace& f) {
    return nlohmann::json{
        {"face", f.face.value},
        {"reason", f.reason == Degeneracy::kRepeatedVertex ? "repeated vertex" : "zero area"}};
  });
  d["reflex_corners"] = first_few(r.reflex_corners, [](const ReflexCorner& c) {
    return nlohmann::json{{"face", c.face.value}, {"vertex", c.vertex.value}};
  });
  d["duplicate_vertices"] = first_few(r.duplicate_vertices, [](const DuplicateVertex& v) {
    return nlohmann::json{{"vertex", v.vertex.value}, {"same_as", v.same_as.value}};
  });
  d["isolated_vertices"] =
      first_few(r.isolated_vertices, [](VertexId v) { return nlohmann::json(v.value); });
  d["boundary_edges"] = first_few(r.boundary, [](const BoundaryEdge& e) {
    return nlohmann::json{{"vertices", {e.tail.value, e.head.value}}, {"face", e.face.value}};
  });
  d["interior_valence2_vertices"] = first_few(r.interior_valence2_vertices, [&](VertexId v) {
    return element_json("vertex", v.value, soup.vertex_lines);
  });
  d["continued_faces"] = first_few(soup.continued_faces, [&](FaceId f) {
    return element_json("face", f.value, soup.face_lines);
  });
  if (soup.dangling_normal_corners > 0) d["dangling_normal"] = soup.dangling_normal;
  return j;
}

std::string yes_no(bool value, const char* yes, const char* no) {
  return value ? yes : no;
}

// "    what: first, second, ... (N in all)" naming the first kListed items; nothing when empty.
template <class Range, class Name>
void list_first(std::ostream& out, const char* what, const Range& items, Name name) {
  if (items.empty()) return;
  out << "    " << what << ":";
  for (std::size_t i = 0; i < items.size() && i < kListed; ++i)
    out << (i == 0 ? " " : ", ") << name(items[i]);
  if (items.size() > kListed) out << ", ... (" << items.size() << " in all)";
  out << '\n';
}

void print_summary(std::ostream& out, const std::string& name, const PolygonSoup& soup,
                   const MeshReport& r, const std::string& halfedge_status) {
  out << name << ": " << r.vertices << " vertices (" << r.vertices_in_file << " in file), "
      << r.faces << " faces, " << r.edges << " edges, " << r.connected_components
      << (r.connected_components == 1 ? " component\n" : " components\n");
  out << "  face sizes:";
  for (const auto& [size, count] : r.face_sizes) out << ' ' << size << ':' << count;
  out << "\n  valences:";
  for (const auto& [valence, count] : r.valences) out << ' ' << valence << ':' << count;
  out << "  (min " << r.valence_min << ", max " << r.valence_max << ")\n";
  out << "  " << yes_no(r.closed, "closed", "open") << ", "
      << yes_no(r.manifold, "manifold", "NON-MANIFOLD") << ", "
      << yes_no(r.oriented, "oriented", "NOT ORIENTED") << "; euler " << r.euler << ", genus "
      << (r.genus ? std::to_string(*r.genus) : std::string("undefined")) << '\n';
  out << "  boundary: " << r.boundary_loops << " loops, " << r.boundary_edges << " edges\n";
  out << "  problems: " << r.nonmanifold_edges.size() << " non-manifold edges, "
      << r.nonmanifold_vertices.size() << " non-manifold vertices, "
      << r.orientation_conflicts.size() << " orientation conflicts, " << r.back_to_back_faces.size()
      << " back-to-back face pairs, " << r.degenerate_faces.size() << " degenerate faces, "
      << r.duplicate_vertices.size() << " duplicate vertices, " << r.isolated_vertices.size()
      << " isolated vertices, " << r.interior_valence2_vertices.size()
      << " valence-2 vertices inside, " << soup.continued_faces.size()
      << " faces continued on the next line\n";
  out << "  shape of faces: " << r.reflex_corners.size()
      << " reflex corners (inside angle above 180 degrees: concave or twisted faces)\n";
  list_first(out, "non-manifold edges", r.nonmanifold_edges, [&](const NonManifoldEdge& e) {
    std::string faces;
    for (FaceId f : e.faces) faces += " " + std::to_string(f.value);
    return "edge " + std::to_string(e.a.value) + "-" + std::to_string(e.b.value) + " in faces" +
           faces;
  });
  list_first(out, "non-manifold vertices", r.nonmanifold_vertices,
             [&](VertexId v) { return describe_vertex(soup, v); });
  list_first(out, "orientation conflicts", r.orientation_conflicts,
             [&](const OrientationConflict& c) {
               return describe_face(soup, c.first) + " and " + describe_face(soup, c.second) +
                      " both run " + std::to_string(c.a.value) + "->" + std::to_string(c.b.value);
             });
  list_first(out, "back-to-back faces", r.back_to_back_faces, [&](const BackToBackFaces& p) {
    return describe_face(soup, p.first) + " and " + describe_face(soup, p.second);
  });
  list_first(out, "degenerate faces", r.degenerate_faces, [&](const DegenerateFace& d) {
    return describe_face(soup, d.face) +
           (d.reason == Degeneracy::kRepeatedVertex ? " repeats a vertex" : " has zero area");
  });
  list_first(out, "reflex corners", r.reflex_corners, [&](const ReflexCorner& c) {
    return describe_face(soup, c.face) + " at vertex " + std::to_string(c.vertex.value);
  });
  list_first(out, "duplicate vertices", r.duplicate_vertices, [&](const DuplicateVertex& d) {
    return describe_vertex(soup, d.vertex) + " = " + std::to_string(d.same_as.value);
  });
  list_first(out, "isolated vertices", r.isolated_vertices,
             [&](VertexId v) { return describe_vertex(soup, v); });
  list_first(out, "boundary edges", r.boundary, [&](const BoundaryEdge& e) {
    return std::to_string(e.tail.value) + "->" + std::to_string(e.head.value) + " of " +
           describe_face(soup, e.face);
  });
  list_first(out, "valence-2 vertices inside", r.interior_valence2_vertices,
             [&](VertexId v) { return describe_vertex(soup, v); });
  list_first(out, "faces continued on the next line", soup.continued_faces,
             [&](FaceId f) { return describe_face(soup, f); });
  if (r.file_normals) {
    out << "  normals: from the file at " << r.file_normals->vertices_with_normals
        << " vertices; corners disagree at " << r.file_normals->disagreeing_vertices << " (max "
        << r.file_normals->max_angle_degrees << " degrees, averaged)\n";
  } else {
    out << "  normals: none in the file (estimated when needed)\n";
  }
  if (soup.dangling_normal_corners > 0)
    out << "  normals: " << soup.dangling_normal_corners
        << " face corners name a normal the file does not define (those corners have none); "
           "first: "
        << soup.dangling_normal << '\n';
  const Eigen::IOFormat row(Eigen::StreamPrecision, Eigen::DontAlignCols, " ", " ");
  out << "  bounding box (" << r.bbox_min.transpose().format(row) << ") - ("
      << r.bbox_max.transpose().format(row) << "), diagonal " << r.diagonal << '\n';
  out << "  halfedge mesh: " << halfedge_status << '\n';
}

void run_info(const InfoOptions& options) {
  if (!options.json.empty()) base::require_output_folder(options.json);
  PolygonSoup soup = read_polygon_soup(options.mesh);
  nlohmann::json repairs = nlohmann::json::array();
  if (options.repair) {
    RepairResult repaired = repair(soup, RepairOptions{options.merge_tolerance});
    for (const std::string& line : repair_lines(repaired)) std::cout << "repair: " << line << '\n';
    repairs = repaired.actions;
    soup = std::move(repaired.soup);
  }
  const MeshReport report = validate(soup);
  std::string halfedge_status = "yes";
  try {
    PolyMesh mesh(soup);
  } catch (const InputError& e) {
    halfedge_status = std::string("no: ") + e.what();
  }
  std::cout << std::setprecision(9);
  print_summary(std::cout, options.mesh, soup, report, halfedge_status);

  if (!options.json.empty()) {
    nlohmann::json j = report_json(soup, report);
    j["file"] = options.mesh;
    j["polymesh"] = halfedge_status == "yes";
    if (options.repair) j["repairs"] = repairs;
    base::write_file_atomically(options.json, [&](std::ostream& out) { out << j.dump(2) << '\n'; });
  }
}

}  // namespace

void add_info_command(CLI::App& app) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* cmd = app.add_subcommand(
      "info", "Counts, topology and problems of a mesh file (OBJ, OFF, PLY, STL)");
  cmd->add_option("mesh", options->mesh, "mesh file")->required();
  cmd->add_option("--json", options->json, "also write the report as JSON to this file");
  cmd->add_flag("--repair", options->repair,
                "report on the mesh as `meshspline repair` would leave it (merged vertices, "
                "degenerate faces removed, faces oriented), each repair counted; `meshspline "
                "repair IN -o OUT` writes it");
  cmd->add_option("--merge-tolerance", options->merge_tolerance,
                  "merge distance for --repair, relative to the bounding-box diagonal")
      ->capture_default_str();
  cmd->callback([options] { run_info(*options); });
}

}  // namespace meshspline::cli
