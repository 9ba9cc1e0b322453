#include "cli/app.hpp"

#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/exit_codes.hpp"
#include "cli/vulkan_session.hpp"
#include "fcomb/vk/physical_device.hpp"
#include "io/output_files.hpp"

#ifndef FCOMB_VERSION
#define FCOMB_VERSION "unknown"
#endif
#ifndef FCOMB_COMMIT
#define FCOMB_COMMIT "unknown"
#endif

namespace fcomb::cli {
namespace {

// CLI11 reads an empty value ("--exposure ''") into a number as 0; every numeric option refuses it instead.
void refuse_empty_numbers(CLI::App& app) {
  for (CLI::Option* opt : app.get_options()) {
    const std::string type = opt->get_type_name();
    if (type.find("FLOAT") == std::string::npos && type.find("INT") == std::string::npos) continue;
    opt->check(CLI::Validator(
        [](std::string& value) -> std::string { return value.empty() ? "an empty value is not a number" : ""; },
        std::string{}));
  }
  for (CLI::App* sub : app.get_subcommands({})) refuse_empty_numbers(*sub);
}

// The driver `version` reports: the device a plain --device-less run selects, or null when there is none.
nlohmann::json default_driver() {
  try {
    const std::unique_ptr<vk::Instance> instance = open_instance(vk::InstanceOptions{});
    const vk::PhysicalDeviceInfo d = vk::select_device(*instance, "");
    return {{"device", d.name},
            {"driver_id", vk::driver_id_name(d.driver_id)},
            {"driver_info", d.driver_info},
            {"api_version", vk::version_string(d.api_version)}};
  } catch (const std::exception&) {
    return nullptr;
  }
}

Command add_version_command(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  const std::string name = app.get_name();
  CLI::App* sub = app.add_subcommand("version", "print the version, the commit it was built from and the driver");
  sub->add_flag("--json", *json, "print them as one JSON object (version, commit, driver: null without a device)");
  return [json, name] {
    const nlohmann::json driver = default_driver();
    if (*json) {
      const nlohmann::json j = {
          {"executable", name}, {"version", FCOMB_VERSION}, {"commit", FCOMB_COMMIT}, {"driver", driver}};
      std::printf("%s\n", j.dump(2).c_str());
    } else {
      std::printf("%s %s (commit %s)\n", name.c_str(), FCOMB_VERSION, FCOMB_COMMIT);
      if (driver.is_null()) {
        std::printf("driver: none (no Vulkan device)\n");
      } else {
        std::printf("driver: %s, %s %s (Vulkan %s)\n", driver["device"].get<std::string>().c_str(),
                    driver["driver_id"].get<std::string>().c_str(), driver["driver_info"].get<std::string>().c_str(),
                    driver["api_version"].get<std::string>().c_str());
      }
    }
    return kExitOk;
  };
}

}  // namespace

int run_app(CLI::App& app, std::initializer_list<CommandMaker> subcommands, int argc, char** argv) {
  io::install_process_guards();
  app.require_subcommand(1);
  app.set_version_flag("--version", fmt::format("{} {} (commit {})", app.get_name(), FCOMB_VERSION, FCOMB_COMMIT));
  std::map<CLI::App*, Command> commands;
  auto add = [&](CommandMaker make) {
    const size_t before = app.get_subcommands({}).size();
    Command run = make(app);
    commands[app.get_subcommands({}).at(before)] = std::move(run);
  };
  for (CommandMaker make : subcommands) add(make);
  add(add_version_command);
  refuse_empty_numbers(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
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
