// What `fcomb render` and `fcomb compare` share before and around their renders: the Vulkan session checked for
// what rendering needs (a graphics queue, the image size, the sample count, target memory), and the mapping of
// their input and image-writing errors to the CLI's one-line exit 2.
#pragma once

#include <chrono>
#include <functional>

#include "cli/vulkan_session.hpp"
#include "render/cli_options.hpp"

namespace fcomb::cli {

using Clock = std::chrono::steady_clock;
inline double ms_since(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

struct RenderSession {
  VulkanSession vulkan;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  const vk::Device& device() const { return *vulkan.device; }
};

// Opens --device (with --validation) and checks, before any large allocation, that it can render --width x
// --height at --samples; throws DeviceSetupError or render::InputError with the reason.
// `extensions`: what the viewer adds (window system, swapchain).
RenderSession open_render_session(const render::CommonCliOptions& c, const SessionExtensions& extensions = {});

// Runs a rendering subcommand's body: render::InputError and render::ImageWriteError become one stderr line and
// exit 2 (the other errors are main's).
int run_render_command(const std::function<int()>& body);

}  // namespace fcomb::cli
