// fcomb: cheap specular lobes, their coefficients, and the paper's claims checked.
#include <CLI/CLI.hpp>

#include "cli/app.hpp"

int main(int argc, char** argv) {
  using namespace fcomb::cli;
  CLI::App app{"fcomb: polynomial Blinn-Phong lobes (Romanyuk et al. 2023) on the host and in GLSL", "fcomb"};
  return run_app(app,
                 {add_coeffs_command, add_analyze_command, add_conform_command, add_devices_command, add_render_command,
                  add_compare_command, add_bench_command, add_report_command, add_export_brdf_command, add_view_command,
                  add_isa_command},
                 argc, argv);
}
