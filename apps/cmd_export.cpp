// meshspline export RESULT -o OUT: converts a result to the format named by OUT's extension
// (.step/.stp, .igs/.iges, .obj, .ply, .msp, .mspb); tessellations take --samples or --chord-tol.
#include <memory>
#include <string>

#include "base/atomic_file.hpp"
#include "commands.hpp"
#include "io/read_result.hpp"
#include "io/write_result.hpp"

namespace meshspline::cli {
namespace {

struct ExportCommandOptions {
  std::string result;
  std::string output;
  int samples = 0;
  double chord_tolerance = 0;
  bool ascii = false;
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
  io::write_result(io::read_result(o.result), o.output, options);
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
  cmd->callback([options] { run_export(*options); });
}

}  // namespace meshspline::cli
