#pragma once
// Each sub-command of the meshspline CLI lives in its own cmd_<name>.cpp and registers
// itself on the application here. A command's callback throws on failure; main() turns any
// exception into one line on stderr and a non-zero exit status.
#include <CLI/CLI.hpp>

namespace meshspline::cli {

void add_info_command(CLI::App& app);
void add_repair_command(CLI::App& app);
void add_export_command(CLI::App& app);
void add_check_command(CLI::App& app);
void add_fairness_command(CLI::App& app);
void add_distance_command(CLI::App& app);
void add_build_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_sections_command(CLI::App& app);
void add_hex_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_view_command(CLI::App& app);

}  // namespace meshspline::cli
