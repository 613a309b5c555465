// meshspline render RESULT -o IMAGE.png --mode shaded|zebra|reflection|gauss|mean|max|min
//                   [--view iso|x|y|z|az,el] [--size WxH] [--stripes N] [--edges] [--range lo:hi]
// A picture of any result drawn from its patches (docs/render.md), written as PNG.
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>

#include "base/atomic_file.hpp"
#include "commands.hpp"
#include "io/read_result.hpp"
#include "meshspline/error.hpp"
#include "render/png_file.hpp"
#include "render/render.hpp"

namespace meshspline::cli {
namespace {

struct RenderCommandOptions {
  std::string result;
  std::string output;
  std::string mode = "shaded";
  std::string view = "iso";
  std::string size = "800x600";
  std::string range;
  int stripes = 12;
  bool edges = false;
};

template <typename T>
bool parse_whole(std::string_view text, T& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size();
}

std::pair<int, int> parse_size(const std::string& text) {
  const std::size_t x = text.find('x');
  int w = 0, h = 0;
  if (x == std::string::npos || !parse_whole(std::string_view(text).substr(0, x), w) ||
      !parse_whole(std::string_view(text).substr(x + 1), h)) {
    throw InputError("--size: expected WIDTHxHEIGHT in pixels, got '" + text + "'");
  }
  return {w, h};
}

render::ColourRange parse_range(const std::string& text) {
  const std::size_t colon = text.find(':');
  render::ColourRange r;
  if (colon == std::string::npos || !parse_whole(std::string_view(text).substr(0, colon), r.low) ||
      !parse_whole(std::string_view(text).substr(colon + 1), r.high) || !std::isfinite(r.low) ||
      !std::isfinite(r.high) || !(r.low < r.high)) {
    throw InputError("--range: expected low:high with low < high, got '" + text + "'");
  }
  return r;
}

void run_render(const RenderCommandOptions& o) {
  if (std::filesystem::path(o.output).extension() != ".png")
    throw InputError(o.output + ": output must be .png");
  base::require_output_folder(o.output);
  render::RenderOptions options;
  options.mode = render::parse_render_mode(o.mode);
  options.view = render::parse_view(o.view);
  std::tie(options.width, options.height) = parse_size(o.size);
  options.stripes = o.stripes;
  options.edges = o.edges;
  if (!o.range.empty()) {
    if (!render::is_curvature_map(options.mode))
      throw InputError("--range applies to the curvature maps (gauss, mean, max, min) only");
    options.range = parse_range(o.range);
  }
  const PatchSet set = io::read_result(o.result);
  const render::Rendering picture = render::render(set, options);
  base::write_file_atomically(
      o.output, [&](std::ostream& out) { render::write_png(out, picture.image); }, true);
  std::cout << o.output << ": " << options.width << "x" << options.height << ", "
            << render::mode_name(options.mode) << ", " << set.patches.size() << " patches";
  if (render::is_curvature_map(options.mode))
    std::cout << ", colour range " << picture.range.low << " .. " << picture.range.high << " ("
              << 100.0 * picture.clipped << "% of the pixels outside)";
  std::cout << '\n';
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto options = std::make_shared<RenderCommandOptions>();
  CLI::App* cmd =
      app.add_subcommand("render",
                         "picture of a result from its patches: shading, zebra, reflection lines, "
                         "curvature maps (PNG)");
  cmd->add_option("RESULT", options->result, "result file (.msp, .mspb, .step, .iges)")->required();
  cmd->add_option("-o,--output", options->output, "PNG file to write")->required();
  cmd->add_option("--mode", options->mode, "shaded, zebra, reflection, gauss, mean, max or min")
      ->capture_default_str();
  cmd->add_option("--view", options->view, "iso, x, y, z or azimuth,elevation in degrees")
      ->capture_default_str();
  cmd->add_option("--size", options->size, "WIDTHxHEIGHT in pixels")->capture_default_str();
  cmd->add_option("--stripes", options->stripes, "zebra, reflection: stripes per 180 degrees")
      ->capture_default_str();
  cmd->add_flag("--edges", options->edges, "draw the patch boundaries");
  cmd->add_option("--range", options->range,
                  "curvature maps: colour range low:high (default: the 2nd to 98th percentile of "
                  "the values shown)");
  cmd->callback([options] { run_render(*options); });
}

}  // namespace meshspline::cli
