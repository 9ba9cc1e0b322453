// fcomb-core: the subcommands that need nothing but a Vulkan loader and driver (devices, coeffs, conform, the
// compute benchmark and the compile-only isa; `version` as fcomb has it), linked without OpenImageIO, tinygltf or GLFW
// so it runs on a bare GPU machine (tools/device-check.sh). Its bench has no fragment section: that one renders scenes.
#include <CLI/CLI.hpp>

#include "cli/app.hpp"

int main(int argc, char** argv) {
  using namespace fcomb::cli;
  CLI::App app{"fcomb-core: fcomb's device checks (conformance, compute benchmark) without the renderer", "fcomb-core"};
  return run_app(app,
                 {add_coeffs_command, add_conform_command, add_devices_command, add_bench_command, add_isa_command},
                 argc, argv);
}
