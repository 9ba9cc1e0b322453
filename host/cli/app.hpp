// The one command-line front end both executables share: `fcomb` (every subcommand) and `fcomb-core` (the
// subcommands that need only a Vulkan device, for bare GPU machines). Both get `--version` and the `version`
// subcommand here, and io::install_process_guards (SIGXFSZ ignored, the SIGINT / SIGTERM clean-up) first thing;
// every numeric option refuses an empty value. Parses, runs the chosen subcommand under run_guarded and returns the
// process exit code (exit_codes.hpp).
#pragma once

#include <initializer_list>

#include <CLI/CLI.hpp>

#include "cli/commands.hpp"

namespace fcomb::cli {

using CommandMaker = Command (*)(CLI::App&);

int run_app(CLI::App& app, std::initializer_list<CommandMaker> subcommands, int argc, char** argv);

}  // namespace fcomb::cli
