// The Vulkan instance and device a GPU subcommand runs on, chosen by --device and with validation on request.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "io/input_failure.hpp"
#include "fcomb/vk/device.hpp"
#include "fcomb/vk/instance.hpp"

namespace fcomb::cli {

// Device errors at set-up (no device, no match, missing feature) are bad input for the CLI: exit 2.
class DeviceSetupError : public io::InputFailure {
 public:
  using io::InputFailure::InputFailure;
};

struct VulkanSession {
  std::unique_ptr<vk::Instance> instance;
  std::unique_ptr<vk::Device> device;
  // Validation messages counted so far (0 when validation is off).
  std::size_t validation_messages() const { return instance->message_count(); }
  std::size_t loader_notices() const { return instance->loader_notice_count(); }  // reported, never a failure
};

// The instance, with "no Vulkan driver found" said in words when the loader finds none; DeviceSetupError on failure.
std::unique_ptr<vk::Instance> open_instance(const vk::InstanceOptions& options);

// Extensions beyond what every command needs: the viewer's window-system and swapchain extensions.
struct SessionExtensions {
  std::vector<std::string> instance;
  std::vector<std::string> device;
};

// float16 is enabled when the device supports it (the f16 variants are skipped, and said so, otherwise).
VulkanSession open_session(const std::string& selector, bool validation, const SessionExtensions& extensions = {});

}  // namespace fcomb::cli
