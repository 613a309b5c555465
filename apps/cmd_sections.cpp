// meshspline sections RESULT [--x a:b:step] [--y ...] [--z ...] [--csv OUT.csv] [--svg OUT.svg]
//                    [--tolerance T]: plane sections X/Y/Z = const of any result, computed on its
// patches (stations, buttocks, waterlines), as CSV polylines and an SVG drawing.
#include <charconv>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "base/atomic_file.hpp"
#include "commands.hpp"
#include "io/read_result.hpp"
#include "meshspline/error.hpp"
#include "meshspline/plane_sections.hpp"

namespace meshspline::cli {
namespace {

struct SectionsOptions {
  std::string result;
  std::array<std::string, 3> ranges;
  std::string csv;
  std::string svg;
  double tolerance = 0.0;
};

double number(const std::string& text, const std::string& option) {
  double v = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
    throw InputError(option + ": '" + text + "' is not a number");
  return v;
}

// "c" or "a:b:step" (a, a + step, ... up to b inclusive, to 1e-9 of a step).
std::vector<double> plane_values(const std::string& range, const std::string& option) {
  if (range.empty()) return {};
  const std::size_t c1 = range.find(':');
  if (c1 == std::string::npos) return {number(range, option)};
  const std::size_t c2 = range.find(':', c1 + 1);
  if (c2 == std::string::npos)
    throw InputError(option + ": expected a:b:step or a single value, got '" + range + "'");
  const double a = number(range.substr(0, c1), option),
               b = number(range.substr(c1 + 1, c2 - c1 - 1), option);
  const double step = number(range.substr(c2 + 1), option);
  if (!(step > 0) || b < a)
    throw InputError(option + ": need a <= b and step > 0 in '" + range + "'");
  const double count = std::floor((b - a) / step + 1e-9);
  if (count > 10000) throw InputError(option + ": more than 10000 planes in '" + range + "'");
  std::vector<double> values;
  for (int i = 0; i <= static_cast<int>(count); ++i) values.push_back(a + i * step);
  return values;
}

void run_sections(const SectionsOptions& o) {
  if (o.csv.empty() && o.svg.empty()) throw InputError("give --csv and/or --svg");
  if (!o.csv.empty()) base::require_output_folder(o.csv);
  if (!o.svg.empty()) base::require_output_folder(o.svg);
  const PatchSet set = io::read_result(o.result);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const Patch& p : set.patches)
    for (const auto& c : p.surface.control_points()) lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
  const double tolerance = o.tolerance > 0 ? o.tolerance : 1e-4 * (hi - lo).norm();
  std::vector<analysis::PlaneSection> sections;
  static constexpr const char* kOption[3] = {"--x", "--y", "--z"};
  for (int axis = 0; axis < 3; ++axis)
    for (double v : plane_values(o.ranges[axis], kOption[axis]))
      sections.push_back(analysis::plane_section(set, axis, v, tolerance));
  std::size_t lines = 0;
  for (const auto& s : sections) lines += s.polylines.size();
  std::cout << sections.size() << " planes, " << lines << " polylines, chord tolerance "
            << tolerance << '\n';
  if (!o.csv.empty())
    base::write_file_atomically(
        o.csv, [&](std::ostream& out) { analysis::write_sections_csv(out, sections); }, false);
  if (!o.svg.empty())
    base::write_file_atomically(
        o.svg, [&](std::ostream& out) { analysis::write_sections_svg(out, sections); }, false);
}

}  // namespace

void add_sections_command(CLI::App& app) {
  auto options = std::make_shared<SectionsOptions>();
  CLI::App* cmd =
      app.add_subcommand("sections", "plane sections X/Y/Z = const of a result (CSV, SVG)");
  cmd->add_option("RESULT", options->result, "result file (.msp, .mspb, .step, .iges)")->required();
  cmd->add_option("--x", options->ranges[0], "stations: a:b:step or one value");
  cmd->add_option("--y", options->ranges[1], "buttocks: a:b:step or one value");
  cmd->add_option("--z", options->ranges[2], "waterlines: a:b:step or one value");
  cmd->add_option("--csv", options->csv, "polylines: axis,value,polyline,vertex,x,y,z");
  cmd->add_option("--svg", options->svg, "body plan, profile and waterlines drawing");
  cmd->add_option("--tolerance", options->tolerance,
                  "chord tolerance (default 1e-4 of the bounding-box diagonal)");
  cmd->callback([options] { run_sections(*options); });
}

}  // namespace meshspline::cli
