// meshspline fairness RESULT [--order N] [--json OUT]: thin-plate energy, area and the
// largest |k| of a result, by Gauss-Legendre quadrature on every knot span.
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "base/atomic_file.hpp"
#include "commands.hpp"
#include "io/read_result.hpp"
#include "meshspline/fairness.hpp"

namespace meshspline::cli {
namespace {

struct FairnessCommandOptions {
  std::string result;
  std::string json;
  int order = FairnessOptions{}.quadrature_order;
};

void run_fairness(const FairnessCommandOptions& options) {
  if (!options.json.empty()) base::require_output_folder(options.json);
  const PatchSet patches = io::read_result(options.result);
  FairnessOptions fairness;
  fairness.quadrature_order = options.order;
  const FairnessReport report = measure_fairness(patches, fairness);
  const bool has_max = report.max_curvature_patch.valid();
  const PatchFairness* worst =
      has_max ? &report.patches[report.max_curvature_patch.index()] : nullptr;
  std::cout << std::setprecision(9) << options.result << ": " << report.patches.size()
            << " patches, Gauss-Legendre order " << report.quadrature_order
            << " per knot span\n  area " << report.area << "\n  thin-plate energy "
            << report.thin_plate_energy << " (integral of k1^2 + k2^2 dA)\n  max |k| "
            << report.max_abs_curvature;
  if (worst) {
    std::cout << " (patch " << report.max_curvature_patch.value << " at u = " << worst->max_u
              << ", v = " << worst->max_v << ")";
  }
  std::cout << '\n';
  if (report.singular_nodes > 0) {
    std::cout << "  " << report.singular_nodes
              << " quadrature nodes with a singular parametrization were left out\n";
  }
  if (!options.json.empty()) {
    nlohmann::ordered_json json;
    json["patches"] = report.patches.size();
    json["quadrature_order"] = report.quadrature_order;
    json["area"] = report.area;
    json["thin_plate_energy"] = report.thin_plate_energy;
    json["max_abs_curvature"] = report.max_abs_curvature;
    json["max_curvature_patch"] = has_max ? nlohmann::ordered_json(report.max_curvature_patch.value)
                                          : nlohmann::ordered_json(nullptr);
    json["singular_nodes"] = report.singular_nodes;
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const PatchFairness& p : report.patches) {
      list.push_back({{"area", p.area},
                      {"thin_plate_energy", p.thin_plate_energy},
                      {"max_abs_curvature", p.max_abs_curvature},
                      {"max_u", p.max_u},
                      {"max_v", p.max_v}});
    }
    json["patch_list"] = list;
    const std::string text = json.dump(2) + "\n";
    base::write_file_atomically(options.json, [&](std::ostream& out) { out << text; });
  }
}

}  // namespace

void add_fairness_command(CLI::App& app) {
  auto options = std::make_shared<FairnessCommandOptions>();
  CLI::App* cmd = app.add_subcommand("fairness", "Thin-plate energy, area and max |k| of a result");
  cmd->add_option("result", options->result, "result file (.msp, .step, .iges)")->required();
  cmd->add_option("--order", options->order, "Gauss-Legendre nodes per knot span per direction")
      ->capture_default_str();
  cmd->add_option("--json", options->json, "also write the figures as JSON to this file");
  cmd->callback([options] { run_fairness(*options); });
}

}  // namespace meshspline::cli
