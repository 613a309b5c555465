// meshspline report RESULT --mesh INPUT -o DIR [--width W] [--height H] [--timings]: one
// self-contained HTML page, DIR/report.html (pictures embedded as PNG data URIs, the sections
// drawing inline as SVG), with the continuity figures of `check`, shaded, zebra and
// mean-curvature pictures from three views, plane sections, the input mesh beside the result,
// and with --timings the wall-clock time of each step (without it the page's bytes depend only
// on the inputs); DIR/continuity.json holds the checker's full report.
#include <cmath>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "base/atomic_file.hpp"
#include "base/base64.hpp"
#include "base/stopwatch.hpp"
#include "commands.hpp"
#include "io/read_result.hpp"
#include "mesh/bounding_box.hpp"
#include "meshspline/continuity.hpp"
#include "meshspline/error.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/mesh_normals.hpp"
#include "meshspline/mesh_soup.hpp"
#include "meshspline/plane_sections.hpp"
#include "render/mesh_patches.hpp"
#include "render/png_file.hpp"
#include "render/render.hpp"
#include "render/viewer_page.hpp"

namespace meshspline::cli {
namespace {

struct ReportOptions {
  std::string result;
  std::string mesh;
  std::string normals = "auto";  // the normals the build interpolated
  std::string directory;
  int width = 480;
  int height = 360;
  bool timings = false;
};

struct Timing {
  std::string step;
  double seconds = 0;
};

// The wall-clock time of each step, in order.
class StepTimes {
 public:
  template <typename F>
  auto time(const std::string& step, F&& f) {
    const base::Stopwatch watch;
    auto value = f();
    timings.push_back({step, watch.seconds()});
    return value;
  }
  std::vector<Timing> timings;
};

std::string png_data_uri(const render::Image& image) {
  std::ostringstream png;
  render::write_png(png, image);
  return "data:image/png;base64," + base::base64(png.str());
}

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

std::string figure(const Extreme& e) {
  if (!e.applies()) return "n/a";
  std::ostringstream s;
  s << std::setprecision(3) << std::scientific << e.value;
  return s.str();
}

void write_continuity_table(std::ostream& out, const ContinuityReport& r) {
  const ContinuityMaxima& m = r.maxima;
  out << "<p>" << r.patches << " patches, " << r.boundaries.size() << " shared boundaries ("
      << (r.adjacency == AdjacencySource::kGeometric ? "matched geometrically" : "from provenance")
      << "), " << r.unmatched.size() << " unmatched, " << r.orientation_conflicts
      << " orientation conflicts; D = " << r.diagonal << " (input mesh bounding box), " << r.samples
      << " samples per boundary and knot line.</p>\n"
      << "<table><tr><th></th><th>G0 gap/D</th><th>G1 rad</th><th>G2 abs</th><th>G2 "
         "rel</th></tr>\n";
  const auto row = [&](const std::string& label, const Extreme& g0, const Extreme& g1,
                       const Extreme& a, const Extreme& rel) {
    out << "<tr><td>" << label << "</td><td>" << figure(g0) << "</td><td>" << figure(g1)
        << "</td><td>" << figure(a) << "</td><td>" << figure(rel) << "</td></tr>\n";
  };
  row("boundaries (" + std::to_string(r.boundaries.size()) + ")", m.g0, m.g1, m.g2_abs, m.g2_rel);
  row("vertices (" + std::to_string(r.vertices.size()) + ")", m.vertex_g0, m.vertex_g1,
      m.vertex_g2_abs, m.vertex_g2_rel);
  row("knot lines (" + std::to_string(r.knot_lines.size()) + ")", m.interior_g0, m.interior_g1,
      m.interior_g2_abs, m.interior_g2_rel);
  out << "</table>\n";
  if (r.interpolation) {
    out << "<p>Interpolation of " << r.interpolation->vertices << " mesh vertices: distance/D "
        << std::scientific << std::setprecision(3) << r.interpolation->position_max;
    if (r.interpolation->has_normals)
      out << ", normal angle " << r.interpolation->normal_max << " rad";
    out << std::defaultfloat << ".</p>\n";
  }
}

void write_timings_table(std::ostream& out, const std::vector<Timing>& timings) {
  out << "<h2>Timings</h2>\n<table>\n";
  double total = 0;
  for (const Timing& t : timings) {
    out << "<tr><td style=\"text-align:left\">" << escaped(t.step) << "</td><td>" << std::fixed
        << std::setprecision(3) << t.seconds << " s</td></tr>\n";
    total += t.seconds;
  }
  out << "<tr><th style=\"text-align:left\">total</th><th>" << total << " s</th></tr>\n</table>\n";
}

// Seven planes across the middle 80 % of the box in each axis.
std::vector<analysis::PlaneSection> sections_of(const PatchSet& set) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const Patch& p : set.patches)
    for (const auto& c : p.surface.control_points()) lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
  const double tolerance = 1e-4 * (hi - lo).norm();
  std::vector<analysis::PlaneSection> sections;
  for (int axis = 0; axis < 3; ++axis) {
    for (int k = 0; k < 7; ++k) {
      const double value = lo[axis] + (hi[axis] - lo[axis]) * (0.1 + 0.8 * k / 6.0);
      sections.push_back(analysis::plane_section(set, axis, value, tolerance));
    }
  }
  return sections;
}

// Refuses, before any work, a report folder that cannot be made: a file stands at it or at one
// of the folders it would be made in; or one named like a page (x.html), which would become a
// folder holding report.html.
void require_report_folder(const std::filesystem::path& directory) {
  std::error_code error;
  const std::string extension = directory.extension().string();
  if ((extension == ".html" || extension == ".htm") &&
      !std::filesystem::is_directory(directory, error))
    throw InputError("-o is the folder for report.html and continuity.json, and '" +
                     directory.string() + "' names a page: give a folder (-o " +
                     (directory.parent_path() / directory.stem()).string() + ")");
  for (std::filesystem::path p = directory; !p.empty(); p = p.parent_path()) {
    if (std::filesystem::is_directory(p, error)) return;
    if (std::filesystem::exists(p, error))
      throw InputError("cannot write the report into '" + directory.string() + "': '" + p.string() +
                       "' is not a folder");
    if (p == p.parent_path()) return;
  }
}

void run_report(const ReportOptions& o) {
  require_report_folder(o.directory);
  const NormalPolicy policy = normal_policy(o.normals, "--normals");
  StepTimes steps;
  const PatchSet set = steps.time("read result", [&] { return io::read_result(o.result); });
  const PolygonSoup soup = steps.time("read mesh", [&] { return read_polygon_soup(o.mesh); });
  const ContinuityReport report = steps.time("continuity check", [&] {
    const PolyMesh mesh(soup);
    ContinuityOptions options;
    options.diagonal = mesh::bounding_box_diagonal(mesh.positions());
    return check_continuity(set, mesh.positions(), vertex_normals(mesh, policy).normals, options);
  });
  render::RenderOptions picture;
  picture.width = o.width;
  picture.height = o.height;
  picture.edges = true;
  const auto draw = [&](const PatchSet& s, render::RenderMode mode, const std::string& view,
                        const std::string& what) {
    picture.mode = mode;
    picture.view = render::parse_view(view);
    return steps.time(what + " " + render::mode_name(mode) + " picture, view " + view,
                      [&] { return png_data_uri(render::render(s, picture).image); });
  };
  const std::string input_picture =
      draw(render::mesh_as_patches(soup), render::RenderMode::shaded, "iso", "input mesh");
  const std::string result_picture = draw(set, render::RenderMode::shaded, "iso", "result");
  const std::vector<std::string> views = {"iso", "x", "z"};
  const std::vector<render::RenderMode> modes = {
      render::RenderMode::shaded, render::RenderMode::zebra, render::RenderMode::mean};
  std::vector<std::vector<std::string>> pictures;
  for (const render::RenderMode mode : modes) {
    pictures.emplace_back();
    for (const std::string& view : views)
      pictures.back().push_back(draw(set, mode, view, "result"));
  }
  const std::string viewer = steps.time("viewer", [&] {
    render::ViewerInput input;
    input.title = std::filesystem::path(o.result).filename().string();
    input.mesh = PolyMesh(soup);
    input.marks = render::worst_places(set, report);
    return render::viewer_page(set, input);
  });
  const std::string svg = steps.time("plane sections", [&] {
    std::ostringstream out;
    analysis::write_sections_svg(out, sections_of(set));
    return out.str();
  });

  const std::filesystem::path dir(o.directory);
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error)
    throw InputError("cannot make the report folder '" + dir.string() + "': " + error.message());
  base::write_file_atomically(dir / "continuity.json",
                              [&](std::ostream& out) { out << to_json(report); });
  base::write_file_atomically(dir / "viewer.html", [&](std::ostream& out) { out << viewer; });
  base::write_file_atomically(dir / "report.html", [&](std::ostream& out) {
    const std::string title = std::filesystem::path(o.result).filename().string();
    out << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>meshspline report: "
        << escaped(title) << "</title>\n<style>body{font-family:sans-serif;margin:2em}"
        << "table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:2px 8px;"
        << "text-align:right}img{margin:2px}svg{max-width:100%;height:auto}</style></head><body>\n"
        << "<h1>" << escaped(title) << " (" << escaped(set.method) << ", " << set.patches.size()
        << " patches) from " << escaped(o.mesh) << "</h1>\n<h2>Continuity</h2>\n";
    write_continuity_table(out, report);
    out << "<h2>Input mesh and result</h2>\n<p>" << soup.positions.size() << " vertices, "
        << soup.faces.size() << " faces</p>\n<img alt=\"input mesh\" src=\"" << input_picture
        << "\"><img alt=\"result\" src=\"" << result_picture << "\">\n";
    out << "<h2>Viewer</h2>\n<p>Turn it under zebra stripes and curvature colours "
        << "(<a href=\"viewer.html\">viewer.html</a> alone):</p>\n"
        << "<iframe src=\"viewer.html\" title=\"viewer\" style=\"width:100%;height:640px;"
        << "border:1px solid #bbb\"></iframe>\n";
    for (std::size_t m = 0; m < modes.size(); ++m) {
      out << "<h2>" << render::mode_name(modes[m]) << "</h2>\n<p>";
      for (std::size_t v = 0; v < views.size(); ++v)
        out << "<img alt=\"" << render::mode_name(modes[m]) << " " << views[v] << "\" src=\""
            << pictures[m][v] << "\">";
      out << "</p>\n";
    }
    out << "<h2>Plane sections</h2>\n" << svg << "\n";
    if (o.timings) write_timings_table(out, steps.timings);
    out << "</body></html>\n";
  });
  std::cout << (dir / "report.html").string() << ": " << set.patches.size() << " patches, "
            << 2 + modes.size() * views.size() << " pictures and the viewer\n";
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto options = std::make_shared<ReportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "report", "one self-contained HTML page: continuity figures, pictures, sections");
  cmd->add_option("RESULT", options->result, "result file (.msp, .mspb, .step, .iges)")->required();
  cmd->add_option("--mesh", options->mesh, "the input mesh of the result")->required();
  cmd->add_option("--normals", options->normals,
                  "the normals the result should interpolate, as `build --normals` chose them: "
                  "auto (default), file or estimated");
  cmd->add_option("-o,--output", options->directory, "folder for report.html and continuity.json")
      ->required();
  cmd->add_option("--width", options->width, "picture width in pixels")->capture_default_str();
  cmd->add_option("--height", options->height, "picture height in pixels")->capture_default_str();
  cmd->add_flag("--timings", options->timings,
                "add the wall-clock time of each step (the page then differs from run to run)");
  cmd->callback([options] { run_report(*options); });
}

}  // namespace meshspline::cli
