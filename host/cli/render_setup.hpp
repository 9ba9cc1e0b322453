// What `fcomb render`, `fcomb compare` and `fcomb view` share before their renders: the Vulkan session checked for
// what rendering needs (a graphics queue, the image size, the sample count, target memory).
#pragma once

#include <chrono>

#include "cli/vulkan_session.hpp"
#include "cli/render_options.hpp"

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

}  // namespace fcomb::cli
