// `fcomb devices`: the Vulkan devices --device can select.
#include <cstdio>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "io/output_files.hpp"
#include "cli/vulkan_session.hpp"
#include "fcomb/vk/error.hpp"
#include "fcomb/vk/instance.hpp"
#include "fcomb/vk/physical_device.hpp"

namespace fcomb::cli {
namespace {

int run(const std::string& json_path) {
  // The --json is staged now: an unwritable one fails before the work, not after it (io::StagedOutputs).
  io::StagedOutputs outputs;
  if (!json_path.empty()) outputs.stage(json_path);
  std::vector<vk::PhysicalDeviceInfo> devices;
  const std::unique_ptr<vk::Instance> instance = open_instance(vk::InstanceOptions{});
  try {
    devices = vk::list_devices(*instance);
  } catch (const vk::Error& e) {
    throw DeviceSetupError(e.what());
  }
  if (devices.empty()) throw DeviceSetupError("no Vulkan devices found");
  nlohmann::json j = nlohmann::json::array();
  for (const auto& d : devices) {
    std::printf("%s\n", vk::describe(d).c_str());
    j.push_back({{"index", d.index},
                 {"name", d.name},
                 {"type", vk::device_type_name(d.type)},
                 {"driver_id", vk::driver_id_name(d.driver_id)},
                 {"driver_info", d.driver_info},
                 {"api_version", vk::version_string(d.api_version)},
                 {"conformant", d.conformant()}});
  }
  if (!json_path.empty()) outputs.write(json_path, j.dump(2) + "\n");
  outputs.commit();
  return kExitOk;
}

}  // namespace

Command add_devices_command(CLI::App& app) {
  auto json_path = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("devices", "list the Vulkan devices --device can select");
  sub->add_option("--json", *json_path, "also write the list as JSON");
  return [json_path] { return run(*json_path); };
}

}  // namespace fcomb::cli
