// meshspline eval RESULT --at POINTS: value and gradient of a height field (x y f fx fy) or
// point and unit normal of a surface (x y z nx ny nz) at each given point, one line each.
// Height-field points outside the triangulation print nan; surface points are first moved
// to the closest point of the triangulated domain.
#include <cstdio>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "io/read_result.hpp"
#include "meshspline/clough_tocher_result.hpp"
#include "meshspline/error.hpp"
#include "meshspline/scattered_points.hpp"

namespace meshspline::cli {
namespace {

struct EvalOptions {
  std::string result;
  std::string at;
  std::string mode;  // for results that do not record it (STEP, IGES)
};

void run_eval(const EvalOptions& o) {
  using Result = clough_tocher::CloughTocherResult;
  std::optional<Result::Kind> kind;
  if (o.mode == "height")
    kind = Result::Kind::kHeightField;
  else if (o.mode == "surface")
    kind = Result::Kind::kSurface;
  else if (!o.mode.empty())
    throw InputError("--mode must be height or surface, not '" + o.mode + "'");
  const Result result(io::read_result(o.result), kind);
  const auto points =
      clough_tocher::read_scattered_points(o.at, result.height_field() ? 2 : 3).points;
  for (const Eigen::Vector3d& p : points) {
    if (result.height_field()) {
      const auto s = result.evaluate(Eigen::Vector2d(p.x(), p.y()));
      if (s)
        std::printf("%.17g %.17g %.17g %.17g %.17g\n", p.x(), p.y(), s->value, s->gradient.x(),
                    s->gradient.y());
      else
        std::printf("%.17g %.17g nan nan nan\n", p.x(), p.y());
    } else {
      const auto s = result.evaluate(p);
      std::printf("%.17g %.17g %.17g %.17g %.17g %.17g\n", s.point.x(), s.point.y(), s.point.z(),
                  s.normal.x(), s.normal.y(), s.normal.z());
    }
  }
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto options = std::make_shared<EvalOptions>();
  CLI::App* cmd = app.add_subcommand(
      "eval",
      "evaluate a Clough-Tocher result at points: 'x y f fx fy' (height field; nan outside the "
      "triangulation) or 'x y z nx ny nz' (surface, at the closest point of the domain) per line");
  cmd->add_option("RESULT", options->result, "result file (.msp, .mspb, .step, .iges)")->required();
  cmd->add_option("--at", options->at, "points: x y per line (height field) or x y z (surface)")
      ->required();
  cmd->add_option("--mode", options->mode,
                  "height or surface, for STEP/IGES results (.msp records it)");
  cmd->callback([options] { run_eval(*options); });
}

}  // namespace meshspline::cli
