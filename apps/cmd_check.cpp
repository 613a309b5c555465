// meshspline check RESULT [--mesh INPUT] [--json OUT] [--samples N] [--adjacency SOURCE]
//                         [--match-tolerance T]
// The continuity report of measuring-smoothness.md: a one-screen summary on stdout and,
// with --json, every figure and the per-boundary list.
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "base/atomic_file.hpp"
#include "commands.hpp"
#include "io/read_result.hpp"
#include "mesh/bounding_box.hpp"
#include "meshspline/continuity.hpp"
#include "meshspline/error.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/mesh_normals.hpp"
#include "meshspline/mesh_soup.hpp"
#include "meshspline/shape.hpp"
#include "shape_lines.hpp"

namespace meshspline::cli {
namespace {

constexpr int kMinimumSamples = 33;    // measuring-smoothness.md: N >= 33, ends included
constexpr int kMaximumSamples = 4097;  // the time grows with N: 10^7 samples ran for minutes

struct CheckOptions {
  std::string result;
  std::string mesh;
  std::string normals = "auto";  // with --mesh: the normals the build interpolated
  std::string json;
  int samples = kMinimumSamples;
  AdjacencySource adjacency = AdjacencySource::kAuto;
  double match_tolerance = ContinuityOptions{}.match_tolerance;
};

std::string figure(const Extreme& e) {
  if (!e.applies()) return "n/a";
  std::ostringstream s;
  s << std::setprecision(3) << std::scientific << e.value;
  return s.str();
}

std::string boundary_name(const PatchBoundary& b) {
  return "patch " + std::to_string(b.patch.value) + " " + side_name(b.side);
}

void print_row(std::ostream& out, const std::string& label, const Extreme& g0, const Extreme& g1,
               const Extreme& g2_abs, const Extreme& g2_rel, const std::string& worst) {
  out << "  " << std::left << std::setw(22) << label << std::right << std::setw(11) << figure(g0)
      << std::setw(11) << figure(g1) << std::setw(11) << figure(g2_abs) << std::setw(11)
      << figure(g2_rel) << (worst.empty() ? "" : "   worst G1: " + worst) << '\n';
}

void print_summary(std::ostream& out, const std::string& name, const ContinuityReport& r,
                   bool diagonal_from_mesh) {
  const ContinuityMaxima& m = r.maxima;
  out << name << ": " << r.patches << " patches, " << r.boundaries.size() << " shared boundaries ("
      << (r.adjacency == AdjacencySource::kGeometric ? "matched geometrically" : "from provenance")
      << "), " << r.unmatched.size() << " unmatched, " << r.multiply_matched.size()
      << " multiply matched, " << r.degenerate.size() << " collapsed sides, "
      << r.orientation_conflicts << " orientation conflicts\n";
  out << "  D = " << std::setprecision(6) << r.diagonal
      << (diagonal_from_mesh ? " (input mesh bounding box)" : " (control-point bounding box)")
      << ", " << r.samples << " samples per boundary and knot line\n";
  out << "  " << std::left << std::setw(22) << "" << std::right << std::setw(11) << "G0 gap/D"
      << std::setw(11) << "G1 rad" << std::setw(11) << "G2 abs" << std::setw(11) << "G2 rel"
      << '\n';
  std::string worst_edge;
  if (m.g1.applies()) {
    const BoundaryContinuity& b = r.boundaries[static_cast<std::size_t>(m.g1.index)];
    std::ostringstream s;
    s << boundary_name(b.a) << " / " << boundary_name(b.b) << " at t = " << b.at.g1;
    worst_edge = s.str();
  }
  print_row(out, "boundaries (" + std::to_string(r.boundaries.size()) + ")", m.g0, m.g1, m.g2_abs,
            m.g2_rel, worst_edge);
  std::string worst_vertex;
  if (m.vertex_g1.applies()) {
    const VertexContinuity& v = r.vertices[static_cast<std::size_t>(m.vertex_g1.index)];
    std::ostringstream s;
    s << "(" << v.position.x() << ", " << v.position.y() << ", " << v.position.z() << "), "
      << v.corners.size() << " corners";
    worst_vertex = s.str();
  }
  print_row(out, "vertices (" + std::to_string(r.vertices.size()) + ")", m.vertex_g0, m.vertex_g1,
            m.vertex_g2_abs, m.vertex_g2_rel, worst_vertex);
  std::string worst_line;
  if (m.interior_g1.applies()) {
    const KnotLineContinuity& k = r.knot_lines[static_cast<std::size_t>(m.interior_g1.index)];
    std::ostringstream s;
    s << "patch " << k.patch.value << (k.direction == 0 ? " u = " : " v = ") << k.knot;
    worst_line = s.str();
  }
  print_row(out, "knot lines (" + std::to_string(r.knot_lines.size()) + ")", m.interior_g0,
            m.interior_g1, m.interior_g2_abs, m.interior_g2_rel, worst_line);
  int unmeasured_g1 = 0;
  int unmeasured_g2 = 0;
  for (const BoundaryContinuity& b : r.boundaries) {
    unmeasured_g1 += b.unmeasured_g1;
    unmeasured_g2 += b.unmeasured_g2;
  }
  if (unmeasured_g1 + unmeasured_g2 > 0) {
    out << "  not measured (singular parametrization): G1 at " << unmeasured_g1 << " and G2 at "
        << unmeasured_g2 << " boundary samples\n";
  }
  if (r.interpolation) {
    const InterpolationReport& i = *r.interpolation;
    out << "  interpolation of " << i.vertices << " mesh vertices: distance/D " << std::scientific
        << std::setprecision(3) << i.position_max << " (vertex " << i.position_worst.value
        << "), normal angle ";
    if (i.has_normals) {
      out << i.normal_max << " rad (vertex " << i.normal_worst.value << ")\n";
    } else {
      out << "n/a\n";
    }
    out << std::defaultfloat;
  }
  if (!r.unmatched.empty()) {
    out << "  unmatched:";
    for (std::size_t k = 0; k < r.unmatched.size() && k < 8; ++k) {
      out << (k ? ", " : " ") << boundary_name(r.unmatched[k]);
    }
    out << (r.unmatched.size() > 8 ? ", ...\n" : "\n");
  }
}

void run_check(const CheckOptions& options) {
  if (options.samples < kMinimumSamples) {
    throw InputError("--samples must be at least " + std::to_string(kMinimumSamples) +
                     " (both ends included), got " + std::to_string(options.samples));
  }
  if (options.samples > kMaximumSamples) {
    throw InputError("--samples must be at most " + std::to_string(kMaximumSamples) + ", got " +
                     std::to_string(options.samples));
  }
  if (!options.json.empty()) base::require_output_folder(options.json);
  if (options.mesh.empty() && options.normals != "auto")
    throw InputError("--normals applies with --mesh only (the normals of the input mesh)");
  const PatchSet patches = io::read_result(options.result);
  ContinuityOptions continuity;
  continuity.samples = options.samples;
  continuity.adjacency = options.adjacency;
  continuity.match_tolerance = options.match_tolerance;
  ContinuityReport report;
  std::optional<PolygonSoup> soup;
  if (options.mesh.empty()) {
    report = check_continuity(patches, continuity);
  } else {
    const NormalPolicy policy = normal_policy(options.normals, "--normals");
    soup = read_polygon_soup(options.mesh);
    const PolyMesh mesh(*soup);
    const VertexNormals normals = vertex_normals(mesh, policy);
    continuity.diagonal = mesh::bounding_box_diagonal(mesh.positions());
    report = check_continuity(patches, mesh.positions(), normals.normals, continuity);
  }
  print_summary(std::cout, options.result, report, !options.mesh.empty());
  const ShapeReport shape =
      soup ? measure_shape_against_subdivision(patches, *soup) : measure_shape(patches, nullptr);
  print_shape(shape);
  if (!options.json.empty()) {
    const std::string text = to_json(report, shape);
    base::write_file_atomically(options.json, [&](std::ostream& out) { out << text; });
  }
}

}  // namespace

void add_check_command(CLI::App& app) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* cmd = app.add_subcommand(
      "check",
      "Measure G0/G1/G2 continuity and shape (distance from the input faces, curvature times "
      "face size, thin-plate energy, self-intersections) of a result (.msp, .mspb, .step, "
      ".iges) and, with --mesh, how well it interpolates the input mesh and how its curvature "
      "compares with the Catmull-Clark limit surface of that mesh (docs/measuring-smoothness.md)");
  cmd->add_option("result", options->result, "result file")->required();
  cmd->add_option("--mesh", options->mesh,
                  "input mesh the result should interpolate (vertex positions and normals); "
                  "its bounding-box diagonal becomes D");
  cmd->add_option("--normals", options->normals,
                  "with --mesh: the normals the result should interpolate, as `build --normals` "
                  "chose them: auto (default), file or estimated");
  cmd->add_option("--json", options->json, "also write the full report as JSON to this file");
  cmd->add_option("--samples", options->samples, "samples per boundary and knot line, 33..4097")
      ->capture_default_str();
  const std::map<std::string, AdjacencySource> sources = {
      {"auto", AdjacencySource::kAuto},
      {"provenance", AdjacencySource::kProvenance},
      {"geometric", AdjacencySource::kGeometric}};
  cmd->add_option("--adjacency", options->adjacency,
                  "which boundaries meet: auto (the file's adjacency if any, else geometric "
                  "matching), provenance or geometric")
      ->transform(CLI::CheckedTransformer(sources, CLI::ignore_case))
      ->default_str("auto");
  cmd->add_option("--match-tolerance", options->match_tolerance,
                  "geometric matching and corner grouping distance, relative to D")
      ->capture_default_str();
  cmd->callback([options] { run_check(*options); });
}

}  // namespace meshspline::cli
