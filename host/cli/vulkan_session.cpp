#include "cli/vulkan_session.hpp"

#include "fcomb/vk/error.hpp"
#include "fcomb/vk/physical_device.hpp"

namespace fcomb::cli {

std::unique_ptr<vk::Instance> open_instance(const vk::InstanceOptions& options) {
  try {
    return std::make_unique<vk::Instance>(options);
  } catch (const vk::Error& e) {
    // The loader's word for "it found no driver at all" is this code; say it in words, with what to check.
    if (e.result() == VK_ERROR_INCOMPATIBLE_DRIVER) {
      throw DeviceSetupError(std::string("no Vulkan driver found (") + e.what() +
                             "); install one (Debian: mesa-vulkan-drivers) or check VK_DRIVER_FILES / "
                             "VK_ICD_FILENAMES");
    }
    throw DeviceSetupError(e.what());
  }
}

VulkanSession open_session(const std::string& selector, bool validation, const SessionExtensions& extensions) {
  VulkanSession s;
  try {
    vk::InstanceOptions io;
    io.validation = validation;
    io.synchronization_validation = validation;
    io.extensions = extensions.instance;
    s.instance = open_instance(io);
    const vk::PhysicalDeviceInfo info = vk::select_device(*s.instance, selector);
    vk::DeviceOptions dopt;
    dopt.selector = selector;
    dopt.extensions = extensions.device;
    const vk::DeviceFeatures supported = vk::supported_features(*s.instance, info);
    dopt.features.shader_float16 = supported.shader_float16;
    dopt.features.host_query_reset = supported.host_query_reset;
    s.device = std::make_unique<vk::Device>(*s.instance, dopt);
  } catch (const vk::Error& e) {
    throw DeviceSetupError(e.what());
  }
  return s;
}

}  // namespace fcomb::cli
