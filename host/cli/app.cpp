#include "cli/app.hpp"

#include <cstdio>
#include <map>

#include "cli/exit_codes.hpp"

namespace fcomb::cli {

int run_app(CLI::App& app, std::initializer_list<CommandMaker> subcommands, int argc, char** argv) {
  app.require_subcommand(1);
  std::map<CLI::App*, Command> commands;
  for (CommandMaker make : subcommands) {
    const size_t before = app.get_subcommands({}).size();
    Command run = make(app);
    commands[app.get_subcommands({}).at(before)] = std::move(run);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: error: %s (see %s --help)\n", app.get_name().c_str(), printable(e.what()).c_str(),
                 app.get_name().c_str());
    return kExitBadInput;
  }
  for (auto& [sub, run] : commands) {
    if (sub->parsed()) return run_guarded(run);
  }
  return kExitBadInput;
}

}  // namespace fcomb::cli
