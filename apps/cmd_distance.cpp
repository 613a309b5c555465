// meshspline distance RESULT (--sphere cx cy cz r | --torus cx cy cz R r |
//                             --cylinder px py pz ax ay az r | --plane px py pz nx ny nz)
//                            [--samples N] [--json OUT]
// Max and RMS distance of a dense sampling of the result from an analytic surface (the
// torus axis is z).
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "base/atomic_file.hpp"
#include "commands.hpp"
#include "io/read_result.hpp"
#include "meshspline/distance.hpp"
#include "meshspline/error.hpp"

namespace meshspline::cli {
namespace {

struct DistanceCommandOptions {
  std::string result;
  std::string json;
  std::vector<double> sphere;
  std::vector<double> torus;
  std::vector<double> cylinder;
  std::vector<double> plane;
  int samples = DistanceOptions{}.samples_per_span;
};

struct Target {
  AnalyticSurface surface;
  std::string size_name;
};

Target target_of(const DistanceCommandOptions& o) {
  const int given = !o.sphere.empty() + !o.torus.empty() + !o.cylinder.empty() + !o.plane.empty();
  if (given != 1) {
    throw InputError("give exactly one of --sphere, --torus, --cylinder, --plane (got " +
                     std::to_string(given) + ")");
  }
  const auto& s = o.sphere;
  if (!s.empty()) return {Sphere{{s[0], s[1], s[2]}, s[3]}, "radius"};
  const auto& t = o.torus;
  if (!t.empty()) {
    return {Torus{{t[0], t[1], t[2]}, Eigen::Vector3d::UnitZ(), t[3], t[4]}, "tube radius r"};
  }
  const auto& c = o.cylinder;
  if (!c.empty()) return {Cylinder{{c[0], c[1], c[2]}, {c[3], c[4], c[5]}, c[6]}, "radius"};
  const auto& p = o.plane;
  return {Plane{{p[0], p[1], p[2]}, {p[3], p[4], p[5]}}, "control-point bounding-box diagonal"};
}

void run_distance(const DistanceCommandOptions& options) {
  const Target target = target_of(options);
  if (!options.json.empty()) base::require_output_folder(options.json);
  const PatchSet patches = io::read_result(options.result);
  DistanceOptions distance;
  distance.samples_per_span = options.samples;
  const DistanceReport report = measure_distance(patches, target.surface, distance);
  std::cout << std::setprecision(6) << options.result << ": " << report.samples << " samples on "
            << patches.patches.size() << " patches\n  max distance " << report.max_abs << " ("
            << report.max_rel << " of the " << target.size_name << " " << report.size << ")";
  if (report.worst_patch.valid()) {
    std::cout << " at patch " << report.worst_patch.value << " u = " << report.worst_u
              << ", v = " << report.worst_v;
  }
  std::cout << "\n  RMS distance " << report.rms_abs << " (" << report.rms_rel
            << "), area-weighted\n";
  if (!options.json.empty()) {
    nlohmann::ordered_json json;
    json["samples"] = report.samples;
    json["size"] = report.size;
    json["size_is"] = target.size_name;
    json["max_abs"] = report.max_abs;
    json["rms_abs"] = report.rms_abs;
    json["max_rel"] = report.max_rel;
    json["rms_rel"] = report.rms_rel;
    json["worst"] = report.worst_patch.valid()
                        ? nlohmann::ordered_json({{"patch", report.worst_patch.value},
                                                  {"u", report.worst_u},
                                                  {"v", report.worst_v}})
                        : nlohmann::ordered_json(nullptr);
    const std::string text = json.dump(2) + "\n";
    base::write_file_atomically(options.json, [&](std::ostream& out) { out << text; });
  }
}

}  // namespace

void add_distance_command(CLI::App& app) {
  auto options = std::make_shared<DistanceCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "distance", "Max and RMS distance of a result from a sphere, torus, cylinder or plane");
  cmd->add_option("result", options->result, "result file (.msp, .step, .iges)")->required();
  cmd->add_option("--sphere", options->sphere, "cx cy cz r")->expected(4);
  cmd->add_option("--torus", options->torus, "cx cy cz R r (axis z)")->expected(5);
  cmd->add_option("--cylinder", options->cylinder, "px py pz ax ay az r")->expected(7);
  cmd->add_option("--plane", options->plane, "px py pz nx ny nz")->expected(6);
  cmd->add_option("--samples", options->samples,
                  "grid intervals and Gauss-Legendre order per knot span")
      ->capture_default_str();
  cmd->add_option("--json", options->json, "also write the figures as JSON to this file");
  cmd->callback([options] { run_distance(*options); });
}

}  // namespace meshspline::cli
