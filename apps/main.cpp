#include <exception>
#include <iostream>
#include <vector>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"meshspline: smooth spline surfaces through polygon meshes and scattered points"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "meshspline 0.1.0");
  meshspline::cli::add_info_command(app);
  meshspline::cli::add_repair_command(app);
  meshspline::cli::add_export_command(app);
  meshspline::cli::add_check_command(app);
  meshspline::cli::add_fairness_command(app);
  meshspline::cli::add_distance_command(app);
  meshspline::cli::add_build_command(app);
  meshspline::cli::add_eval_command(app);
  meshspline::cli::add_sections_command(app);
  meshspline::cli::add_hex_command(app);
  meshspline::cli::add_render_command(app);
  meshspline::cli::add_view_command(app);
  meshspline::cli::add_report_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version end parsing with a "success" error: CLI11 prints those.
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    const std::vector<CLI::App*> command = app.get_subcommands();
    std::cerr << "meshspline: error: " << e.what() << " (run 'meshspline "
              << (command.empty() ? "" : command.front()->get_name() + " ") << "--help')\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "meshspline: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
