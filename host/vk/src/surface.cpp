#include "fcomb/vk/surface.hpp"

#include "fcomb/vk/error.hpp"
#include "enumerate.hpp"

namespace fcomb::vk {

Surface::Surface(const Instance& instance, VkSurfaceKHR surface) noexcept
    : surface_(surface, SurfaceDestroy{instance.handle()}) {}

bool Surface::supported_by(const Device& device) const {
  VkBool32 supported = VK_FALSE;
  check(vkGetPhysicalDeviceSurfaceSupportKHR(device.physical_device(), device.queue_family(), handle(), &supported),
        "vkGetPhysicalDeviceSurfaceSupportKHR");
  return supported == VK_TRUE;
}

VkSurfaceCapabilitiesKHR Surface::capabilities(const Device& device) const {
  VkSurfaceCapabilitiesKHR caps{};
  check(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(device.physical_device(), handle(), &caps),
        "vkGetPhysicalDeviceSurfaceCapabilitiesKHR");
  return caps;
}

std::vector<VkSurfaceFormatKHR> Surface::formats(const Device& device) const {
  return detail::enumerate<VkSurfaceFormatKHR>(
      vkGetPhysicalDeviceSurfaceFormatsKHR, "vkGetPhysicalDeviceSurfaceFormatsKHR", device.physical_device(), handle());
}

std::vector<VkPresentModeKHR> Surface::present_modes(const Device& device) const {
  return detail::enumerate<VkPresentModeKHR>(vkGetPhysicalDeviceSurfacePresentModesKHR,
                                             "vkGetPhysicalDeviceSurfacePresentModesKHR", device.physical_device(),
                                             handle());
}

}  // namespace fcomb::vk
