// meshspline view RESULT [--mesh INPUT] -o PAGE.html [--samples K]
// The interactive viewer of a result: one self-contained HTML page (docs/render.md, "Viewer").
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "base/atomic_file.hpp"
#include "commands.hpp"
#include "io/read_result.hpp"
#include "meshspline/continuity.hpp"
#include "meshspline/error.hpp"
#include "meshspline/mesh.hpp"
#include "meshspline/mesh_soup.hpp"
#include "render/viewer_page.hpp"

namespace meshspline::cli {
namespace {

struct ViewCommandOptions {
  std::string result;
  std::string mesh;
  std::string output;
  int samples = 0;
};

void run_view(const ViewCommandOptions& o) {
  if (std::filesystem::path(o.output).extension() != ".html")
    throw InputError(o.output + ": output must be .html");
  base::require_output_folder(o.output);
  base::require_output_is_not_input(o.output, o.result);
  render::ViewerInput input;
  input.title = std::filesystem::path(o.result).filename().string();
  input.samples = o.samples;
  const PatchSet set = io::read_result(o.result);
  if (!o.mesh.empty()) input.mesh = PolyMesh(read_polygon_soup(o.mesh));
  input.marks = render::worst_places(set, check_continuity(set));
  const std::string page = render::viewer_page(set, input);
  base::write_file_atomically(o.output, [&](std::ostream& out) { out << page; });
  std::cout << o.output << ": " << set.patches.size() << " patches, " << page.size() / 1024
            << " kB\n";
}

}  // namespace

void add_view_command(CLI::App& app) {
  auto options = std::make_shared<ViewCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "view",
      "interactive viewer of a result: one self-contained HTML page (WebGL) with shading, zebra, "
      "reflection lines, curvature maps, patch edges, the input mesh, picking and the worst "
      "G0/G1/G2 places");
  cmd->add_option("RESULT", options->result, "result file (.msp, .mspb, .step, .iges)")->required();
  cmd->add_option("--mesh", options->mesh, "the input mesh, drawn as wire and vertices");
  cmd->add_option("-o,--output", options->output, "HTML file to write")->required();
  cmd->add_option("--samples", options->samples,
                  "samples per patch side, 2 to 65 (default: at most 400k samples in all, 4 to 33 "
                  "per side)");
  cmd->callback([options] { run_view(*options); });
}

}  // namespace meshspline::cli
