#include "cli/vulkan_session.hpp"

#include "fcomb/vk/error.hpp"
#include "fcomb/vk/physical_device.hpp"

namespace fcomb::cli {

VulkanSession open_session(const std::string& selector, bool validation, const SessionExtensions& extensions) {
  VulkanSession s;
  try {
    vk::InstanceOptions io;
    io.validation = validation;
    io.synchronization_validation = validation;
    io.extensions = extensions.instance;
    s.instance = std::make_unique<vk::Instance>(io);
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
