#include "analysis/continuity_json.hpp"

#include <utility>

namespace meshspline {
namespace {

using Json = nlohmann::ordered_json;

Json value_or_null(const Extreme& e) {
  return e.applies() ? Json(e.value) : Json(nullptr);
}

Json boundary_json(const PatchBoundary& b) {
  return {{"patch", b.patch.value}, {"side", side_name(b.side)}};
}

Json corner_json(const PatchCorner& c) {
  return {{"patch", c.patch.value}, {"corner", c.corner}};
}

Json jumps_json(const Jumps& j) {
  return {{"g0", j.g0}, {"g1_rad", j.g1}, {"g2_abs", j.g2_abs}, {"g2_rel", j.g2_rel}};
}

Json edge_json(const BoundaryContinuity& e) {
  Json json = {{"a", boundary_json(e.a)},          {"b", boundary_json(e.b)},
               {"reversed", e.reversed},           {"samples", e.samples},
               {"unmeasured_g1", e.unmeasured_g1}, {"unmeasured_g2", e.unmeasured_g2}};
  json.update(jumps_json(e.max));
  return json;
}

Json knot_line_json(const KnotLineContinuity& k) {
  Json json = {{"patch", k.patch.value},
               {"direction", k.direction == 0 ? "u" : "v"},
               {"knot", k.knot},
               {"multiplicity", k.multiplicity},
               {"samples", k.samples},
               {"unmeasured_g1", k.unmeasured_g1},
               {"unmeasured_g2", k.unmeasured_g2}};
  json.update(jumps_json(k.max));
  return json;
}

Json vertex_json(const VertexContinuity& v) {
  Json corners = Json::array();
  for (const PatchCorner& c : v.corners) corners.push_back(corner_json(c));
  Json json = {{"position", {v.position.x(), v.position.y(), v.position.z()}},
               {"corners", corners},
               {"unmeasured_g1", v.unmeasured_g1},
               {"unmeasured_g2", v.unmeasured_g2}};
  json.update(jumps_json(v.spread));
  return json;
}

// Where a boundary maximum occurs: the boundary and the parameter along side a.
Json worst_edge(const ContinuityReport& r, const Extreme& e, double JumpLocations::*at) {
  if (!e.applies()) return nullptr;
  const BoundaryContinuity& b = r.boundaries[static_cast<std::size_t>(e.index)];
  return {{"edge", e.index}, {"a", boundary_json(b.a)}, {"b", boundary_json(b.b)}, {"t", b.at.*at}};
}

Json worst_knot_line(const ContinuityReport& r, const Extreme& e, double JumpLocations::*at) {
  if (!e.applies()) return nullptr;
  const KnotLineContinuity& k = r.knot_lines[static_cast<std::size_t>(e.index)];
  return {{"knot_line", e.index},
          {"patch", k.patch.value},
          {"direction", k.direction == 0 ? "u" : "v"},
          {"knot", k.knot},
          {"t", k.at.*at}};
}

Json worst_vertex(const ContinuityReport& r, const Extreme& e) {
  if (!e.applies()) return nullptr;
  const VertexContinuity& v = r.vertices[static_cast<std::size_t>(e.index)];
  return {{"vertex", e.index},
          {"position", {v.position.x(), v.position.y(), v.position.z()}},
          {"first_corner", corner_json(v.corners.front())}};
}

Json list_json(const std::vector<PatchBoundary>& list) {
  Json json = Json::array();
  for (const PatchBoundary& b : list) json.push_back(boundary_json(b));
  return json;
}

}  // namespace

namespace analysis {

Json continuity_json(const ContinuityReport& r) {
  const ContinuityMaxima& m = r.maxima;
  const std::optional<InterpolationReport>& interp = r.interpolation;
  const bool has_positions = interp && interp->position_worst.valid();
  const bool has_normals = interp && interp->has_normals;
  Json json;
  json["patches"] = r.patches;
  json["diagonal"] = r.diagonal;
  json["samples_per_edge"] = r.samples;
  json["adjacency"] = r.adjacency == AdjacencySource::kGeometric ? "geometric" : "provenance";
  json["shared_edges"] = r.boundaries.size();
  json["unmatched_boundaries"] = r.unmatched.size();
  json["multiply_matched_boundaries"] = r.multiply_matched.size();
  json["degenerate_sides"] = r.degenerate.size();
  json["orientation_conflicts"] = r.orientation_conflicts;
  json["g0_max"] = value_or_null(m.g0);
  json["g1_max_rad"] = value_or_null(m.g1);
  json["g2_max_abs"] = value_or_null(m.g2_abs);
  json["g2_max_rel"] = value_or_null(m.g2_rel);
  json["vertices"] = r.vertices.size();
  json["vertex_g0_max"] = value_or_null(m.vertex_g0);
  json["vertex_g1_max_rad"] = value_or_null(m.vertex_g1);
  json["vertex_g2_max_abs"] = value_or_null(m.vertex_g2_abs);
  json["vertex_g2_max_rel"] = value_or_null(m.vertex_g2_rel);
  json["knot_lines"] = r.knot_lines.size();
  json["interior_g0_max"] = value_or_null(m.interior_g0);
  json["interior_g1_max_rad"] = value_or_null(m.interior_g1);
  json["interior_g2_max_abs"] = value_or_null(m.interior_g2_abs);
  json["interior_g2_max_rel"] = value_or_null(m.interior_g2_rel);
  json["interp_vertices"] = interp ? Json(interp->vertices) : Json(nullptr);
  json["interp_pos_max"] = has_positions ? Json(interp->position_max) : Json(nullptr);
  json["interp_normal_max_rad"] = has_normals ? Json(interp->normal_max) : Json(nullptr);
  json["interp_unmeasured_normals"] = interp ? Json(interp->unmeasured_normals) : Json(nullptr);

  Json worst;
  worst["g0"] = worst_edge(r, m.g0, &JumpLocations::g0);
  worst["g1"] = worst_edge(r, m.g1, &JumpLocations::g1);
  worst["g2_abs"] = worst_edge(r, m.g2_abs, &JumpLocations::g2_abs);
  worst["g2_rel"] = worst_edge(r, m.g2_rel, &JumpLocations::g2_rel);
  worst["vertex_g0"] = worst_vertex(r, m.vertex_g0);
  worst["vertex_g1"] = worst_vertex(r, m.vertex_g1);
  worst["vertex_g2_abs"] = worst_vertex(r, m.vertex_g2_abs);
  worst["vertex_g2_rel"] = worst_vertex(r, m.vertex_g2_rel);
  worst["interior_g0"] = worst_knot_line(r, m.interior_g0, &JumpLocations::g0);
  worst["interior_g1"] = worst_knot_line(r, m.interior_g1, &JumpLocations::g1);
  worst["interior_g2_abs"] = worst_knot_line(r, m.interior_g2_abs, &JumpLocations::g2_abs);
  worst["interior_g2_rel"] = worst_knot_line(r, m.interior_g2_rel, &JumpLocations::g2_rel);
  worst["interp_pos"] =
      has_positions ? Json({{"mesh_vertex", interp->position_worst.value}}) : Json(nullptr);
  worst["interp_normal"] =
      has_normals ? Json({{"mesh_vertex", interp->normal_worst.value}}) : Json(nullptr);
  json["worst"] = std::move(worst);

  Json edges = Json::array();
  for (const BoundaryContinuity& e : r.boundaries) edges.push_back(edge_json(e));
  json["edges"] = std::move(edges);
  Json lines = Json::array();
  for (const KnotLineContinuity& k : r.knot_lines) lines.push_back(knot_line_json(k));
  json["interior_knot_lines"] = std::move(lines);
  Json vertices = Json::array();
  for (const VertexContinuity& v : r.vertices) vertices.push_back(vertex_json(v));
  json["vertex_list"] = std::move(vertices);
  json["unmatched"] = list_json(r.unmatched);
  json["multiply_matched"] = list_json(r.multiply_matched);
  json["degenerate"] = list_json(r.degenerate);
  return json;
}

}  // namespace analysis

std::string to_json(const ContinuityReport& r) {
  return analysis::continuity_json(r).dump(2) + "\n";
}

}  // namespace meshspline
