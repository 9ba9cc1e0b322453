// The fcomb subcommands: each registers its options on the CLI11 app and returns the function that runs it.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace fcomb::cli {

using Command = std::function<int()>;

Command add_coeffs_command(CLI::App& app);
Command add_analyze_command(CLI::App& app);
Command add_conform_command(CLI::App& app);
Command add_devices_command(CLI::App& app);
Command add_render_command(CLI::App& app);
Command add_compare_command(CLI::App& app);
Command add_bench_command(CLI::App& app);
Command add_report_command(CLI::App& app);
Command add_export_brdf_command(CLI::App& app);
Command add_view_command(CLI::App& app);
Command add_isa_command(CLI::App& app);

}  // namespace fcomb::cli
