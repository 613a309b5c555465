// meshspline export RESULT -o OUT: converts a result to the format named by OUT's extension
// (.step/.stp, .igs/.iges, .obj, .ply, .msp, .mspb); tessellations take --samples or --chord-tol;
// --bicubic N writes bicubic approximations of the patches (N spans per side) instead.
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>

#include "analysis/patch_bounds.hpp"

#include "base/atomic_file.hpp"
#include "commands.hpp"
#include "io/read_result.hpp"
#include "io/write_result.hpp"
#include "spline/surface_approximation.hpp"

namespace meshspline::cli {
namespace {

struct ExportCommandOptions {
  std::string result;
  std::string output;
  int samples = 0;
  double chord_tolerance = 0;
  bool ascii = false;
  int bicubic_spans = 0;  // 0: the patches as they are
};

void run_export(const ExportCommandOptions& o) {
  io::require_result_path(o.output);
  base::require_output_is_not_input(o.output, o.result);
  io::ExportOptions options;
  options.source = o.result;
  options.tessellation.samples = o.samples;
  options.tessellation.chord_tolerance = o.chord_tolerance;
  if (o.samples == 0 && o.chord_tolerance == 0) options.tessellation.samples = 9;
  options.ascii = o.ascii;
  const PatchSet patches = io::read_result(o.result);
  if (o.bicubic_spans == 0) {
    io::write_result(patches, o.output, options);
    return;
  }
  const spline::PatchApproximation approximation =
      spline::approximate_patches(patches, o.bicubic_spans);
  io::write_result(approximation.patches, o.output, options);
  std::cout << o.output << ": " << patches.patches.size() << " bicubic patches, " << o.bicubic_spans
            << " x " << o.bicubic_spans << " spans each; largest distance from the patches found "
            << std::scientific << std::setprecision(2)
            << approximation.largest_distance / analysis::control_point_diagonal(patches)
            << " D (at 33 x 33 samples per patch); `meshspline check` measures its continuity\n";
}

}  // namespace

void add_export_command(CLI::App& app) {
  auto options = std::make_shared<ExportCommandOptions>();
  CLI::App* cmd =
      app.add_subcommand("export", "convert a result to STEP, IGES, OBJ, PLY, .msp or .mspb");
  cmd->add_option("RESULT", options->result, "result file (.msp, .mspb, .step, .stp, .igs, .iges)")
      ->required();
  cmd->add_option(
         "-o,--output", options->output,
         "output file; the extension picks the format (.step .stp .igs .iges .obj .ply .msp .mspb)")
      ->required();
  auto* samples = cmd->add_option("--samples", options->samples,
                                  "OBJ/PLY: N x N vertices per patch (default 9)");
  cmd->add_option("--chord-tol", options->chord_tolerance,
                  "OBJ/PLY: sample each patch so the chord error stays below this length")
      ->excludes(samples);
  cmd->add_flag("--ascii", options->ascii, "PLY: ascii instead of binary little-endian");
  cmd->add_option("--bicubic", options->bicubic_spans,
                  "write bicubic approximations of the patches, N x N uniform spans each (1 to "
                  "16), for CAD systems that take low degrees best: sides fitted first, so "
                  "neighbours meet without a gap; G1 and G2 only to the fit's accuracy, which "
                  "`check` measures; the largest distance is printed");
  cmd->callback([options] { run_export(*options); });
}

}  // namespace meshspline::cli
