// fcomb: cheap specular lobes, their coefficients, and the paper's claims checked.
#include <cstdio>
#include <map>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"

int main(int argc, char** argv) {
  using namespace fcomb::cli;
  CLI::App app{"fcomb: polynomial Blinn-Phong lobes (Romanyuk et al. 2023) on the host and in GLSL"};
  app.require_subcommand(1);
  std::map<CLI::App*, Command> commands;
  auto add = [&](Command (*make)(CLI::App&)) {
    const size_t before = app.get_subcommands({}).size();
    Command run = make(app);
    commands[app.get_subcommands({}).at(before)] = std::move(run);
  };
  add(add_coeffs_command);
  add(add_analyze_command);
  add(add_conform_command);
  add(add_devices_command);
  add(add_render_command);
  add(add_compare_command);
  add(add_bench_command);
  add(add_report_command);
  add(add_export_brdf_command);
  add(add_view_command);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "fcomb: error: %s (see fcomb --help)\n", printable(e.what()).c_str());
    return kExitBadInput;
  }
  for (auto& [sub, run] : commands) {
    if (sub->parsed()) return run_guarded(run);
  }
  return kExitBadInput;
}
