// VkSwapchainKHR over a Surface: format and usage negotiated from what the caller can use, its images, acquire and
// present with the out-of-date / suboptimal results turned into a flag the caller reacts to (recreate) rather than
// an exception. Destroying or replacing a swapchain needs its images idle: wait for the queue first.
#pragma once

#include "fcomb/vk/device.hpp"
#include "fcomb/vk/surface.hpp"

#include <chrono>
#include <optional>
#include <span>
#include <vector>

namespace fcomb::vk {

struct SwapchainDesc {
  VkExtent2D extent{};  // wanted size; the surface's currentExtent wins where it has one (X11, Wayland fixed)
  // Surface formats in order of preference (colour space VK_COLOR_SPACE_SRGB_NONLINEAR_KHR); Error if none fits.
  std::vector<VkFormat> formats;
  VkImageUsageFlags required_usage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;  // Error if the surface lacks one
  VkImageUsageFlags optional_usage = 0;                      // added where the surface allows it (see usage())
  VkPresentModeKHR present_mode = VK_PRESENT_MODE_FIFO_KHR;  // FIFO is always supported; others fall back to it
};

// What acquire and present report besides success.
enum class SwapchainStatus { ok, suboptimal, out_of_date };

class Swapchain {
 public:
  // `old` (may be null) is handed to vkCreateSwapchainKHR as oldSwapchain, so a resize can reuse its resources.
  // Throws Error when the surface's extent is 0 x 0 (minimised window): the caller waits for a size first.
  Swapchain(const Device& device, const Surface& surface, const SwapchainDesc& desc, const Swapchain* old = nullptr);

  VkSwapchainKHR handle() const noexcept { return swapchain_.get(); }
  VkFormat format() const noexcept { return format_; }
  VkExtent2D extent() const noexcept { return extent_; }
  VkImageUsageFlags usage() const noexcept { return usage_; }
  const std::vector<VkImage>& images() const noexcept { return images_; }

  // Signals `signal` when the image is ready to be written; nullopt index with out_of_date.
  struct Acquired {
    std::optional<uint32_t> index;
    SwapchainStatus status = SwapchainStatus::ok;
  };
  Acquired acquire(VkSemaphore signal, std::chrono::milliseconds timeout = kDefaultGpuTimeout) const;
  SwapchainStatus present(uint32_t index, VkSemaphore wait) const;

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkExtent2D extent_{};
  VkImageUsageFlags usage_ = 0;
  std::vector<VkImage> images_;  // owned by the swapchain
  DeviceHandle<VkSwapchainKHR, vkDestroySwapchainKHR> swapchain_;
};

}  // namespace fcomb::vk
