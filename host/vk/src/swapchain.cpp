#include "fcomb/vk/swapchain.hpp"

#include "fcomb/vk/error.hpp"

#include <algorithm>
#include <string>

namespace fcomb::vk {
namespace {

std::string format_list(const std::vector<VkSurfaceFormatKHR>& formats) {
  std::string out;
  for (const auto& f : formats) {
    out += (out.empty() ? "" : ", ") + std::to_string(static_cast<int>(f.format)) + "/" +
           std::to_string(static_cast<int>(f.colorSpace));
  }
  return out;
}

}  // namespace

Swapchain::Swapchain(const Device& device, const Surface& surface, const SwapchainDesc& desc, const Swapchain* old)
    : device_(device.handle()), queue_(device.queue()) {
  if (!surface.supported_by(device)) {
    throw UnsupportedError("device '" + device.info().name + "' cannot present to this window's surface");
  }
  const VkSurfaceCapabilitiesKHR caps = surface.capabilities(device);
  if (caps.currentExtent.width != UINT32_MAX) {
    extent_ = caps.currentExtent;
  } else {
    extent_.width = std::clamp(desc.extent.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent_.height = std::clamp(desc.extent.height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  if (extent_.width == 0 || extent_.height == 0) {
    throw UnsupportedError("Swapchain: the surface has no area (minimised window)");
  }
  if ((caps.supportedUsageFlags & desc.required_usage) != desc.required_usage) {
    throw UnsupportedError("Swapchain: the surface does not allow the image usage this needs (supported usage flags " +
                           std::to_string(caps.supportedUsageFlags) + ")");
  }
  usage_ = desc.required_usage | (desc.optional_usage & caps.supportedUsageFlags);

  const auto formats = surface.formats(device);
  for (VkFormat wanted : desc.formats) {
    const bool offered = std::any_of(formats.begin(), formats.end(), [&](const VkSurfaceFormatKHR& f) {
      return f.format == wanted && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
    });
    if (offered) {
      format_ = wanted;
      break;
    }
  }
  if (format_ == VK_FORMAT_UNDEFINED) {
    throw UnsupportedError(
        "Swapchain: none of the wanted formats is offered by the surface (offered format/colour space: " +
        format_list(formats) + ")");
  }

  const auto modes = surface.present_modes(device);
  const bool mode_ok = std::find(modes.begin(), modes.end(), desc.present_mode) != modes.end();

  // One more than the minimum so acquire does not wait for the presentation engine to release an image.
  uint32_t count = caps.minImageCount + 1;
  if (caps.maxImageCount > 0) count = std::min(count, caps.maxImageCount);

  VkCompositeAlphaFlagBitsKHR alpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  if (!(caps.supportedCompositeAlpha & alpha)) {
    for (uint32_t bit = 1; bit <= VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR; bit <<= 1) {
      if (caps.supportedCompositeAlpha & bit) {
        alpha = static_cast<VkCompositeAlphaFlagBitsKHR>(bit);
        break;
      }
    }
  }

  VkSwapchainCreateInfoKHR info{};
  info.sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR;
  info.surface = surface.handle();
  info.minImageCount = count;
  info.imageFormat = format_;
  info.imageColorSpace = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
  info.imageExtent = extent_;
  info.imageArrayLayers = 1;
  info.imageUsage = usage_;
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;  // one queue does everything
  info.preTransform = (caps.supportedTransforms & VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR)
                          ? VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR
                          : caps.currentTransform;
  info.compositeAlpha = alpha;
  info.presentMode = mode_ok ? desc.present_mode : VK_PRESENT_MODE_FIFO_KHR;
  info.clipped = VK_TRUE;
  info.oldSwapchain = old ? old->handle() : VK_NULL_HANDLE;
  VkSwapchainKHR swapchain = VK_NULL_HANDLE;
  check(vkCreateSwapchainKHR(device_, &info, nullptr, &swapchain), "vkCreateSwapchainKHR");
  swapchain_ = make_device_handle<VkSwapchainKHR, vkDestroySwapchainKHR>(device_, swapchain);

  uint32_t image_count = 0;
  check(vkGetSwapchainImagesKHR(device_, swapchain, &image_count, nullptr), "vkGetSwapchainImagesKHR");
  images_.resize(image_count);
  check(vkGetSwapchainImagesKHR(device_, swapchain, &image_count, images_.data()), "vkGetSwapchainImagesKHR");
  images_.resize(image_count);
}

Swapchain::Acquired Swapchain::acquire(VkSemaphore signal, std::chrono::milliseconds timeout) const {
  uint32_t index = 0;
  const auto ns = static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(timeout).count());
  const VkResult r = vkAcquireNextImageKHR(device_, handle(), ns, signal, VK_NULL_HANDLE, &index);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) return {std::nullopt, SwapchainStatus::out_of_date};
  if (r == VK_SUBOPTIMAL_KHR) return {index, SwapchainStatus::suboptimal};
  if (r == VK_TIMEOUT || r == VK_NOT_READY) throw Error("vkAcquireNextImageKHR: GPU timeout", r);
  check(r, "vkAcquireNextImageKHR");
  return {index, SwapchainStatus::ok};
}

SwapchainStatus Swapchain::present(uint32_t index, VkSemaphore wait) const {
  VkSwapchainKHR swapchain = handle();
  VkPresentInfoKHR info{};
  info.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR;
  info.waitSemaphoreCount = 1;
  info.pWaitSemaphores = &wait;
  info.swapchainCount = 1;
  info.pSwapchains = &swapchain;
  info.pImageIndices = &index;
  const VkResult r = vkQueuePresentKHR(queue_, &info);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) return SwapchainStatus::out_of_date;
  if (r == VK_SUBOPTIMAL_KHR) return SwapchainStatus::suboptimal;
  check(r, "vkQueuePresentKHR");
  return SwapchainStatus::ok;
}

}  // namespace fcomb::vk
