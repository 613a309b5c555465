// meshspline repair IN -o OUT [--merge-tolerance T]: the library's repair (mesh_repair.hpp) of a
// mesh file, written to OUT (.obj, .off, .ply) with one line per repair and its count.
#include <iostream>

#include "base/atomic_file.hpp"
#include "commands.hpp"
#include "meshspline/mesh_repair.hpp"
#include "meshspline/mesh_soup.hpp"
#include "repair_lines.hpp"

namespace meshspline::cli {
namespace {

struct RepairCommandOptions {
  std::string input;
  std::string output;
  double merge_tolerance = kMergeRelTolerance;
};

void run_repair(const RepairCommandOptions& o) {
  require_mesh_output_path(o.output);
  base::require_output_is_not_input(o.output, o.input);
  const RepairResult repaired =
      repair(read_polygon_soup(o.input), RepairOptions{o.merge_tolerance});
  for (const std::string& line : repair_lines(repaired)) std::cout << line << '\n';
  const PolygonSoup& soup = repaired.soup;
  if (!soup.normals.empty() && !writes_normals(o.output))
    std::cerr << "meshspline: note: " << o.output
              << " holds positions and faces only (CGAL's OFF and PLY writers); write .obj to "
                 "keep the file's normals\n";
  write_polygon_soup(soup, o.output);
  std::cout << "wrote " << o.output << ": " << soup.positions.size() << " vertices, "
            << soup.faces.size() << " faces\n";
}

}  // namespace

void add_repair_command(CLI::App& app) {
  auto options = std::make_shared<RepairCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "repair",
      "merge coincident vertices, remove degenerate faces, orient faces, split non-manifold "
      "vertices; write the repaired mesh");
  cmd->add_option("mesh", options->input, "mesh file (OBJ, OFF, PLY, STL)")->required();
  cmd->add_option("-o,--output", options->output,
                  "repaired mesh: .obj (keeps the normals), .off or .ply")
      ->required();
  cmd->add_option("--merge-tolerance", options->merge_tolerance,
                  "merge distance, relative to the bounding-box diagonal")
      ->capture_default_str();
  cmd->callback([options] { run_repair(*options); });
}

}  // namespace meshspline::cli
