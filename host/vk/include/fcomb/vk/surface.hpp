// A VkSurfaceKHR made by the window system glue (GLFW's glfwCreateWindowSurface), owned here so it is destroyed
// with the instance's vkDestroySurfaceKHR after every swapchain on it; the layer itself stays window-system free.
#pragma once

#include "fcomb/vk/device.hpp"
#include "fcomb/vk/instance.hpp"

#include <vector>

namespace fcomb::vk {

class Surface {
 public:
  // Takes ownership of `surface`, created on `instance` (which must outlive it).
  Surface(const Instance& instance, VkSurfaceKHR surface) noexcept;

  VkSurfaceKHR handle() const noexcept { return surface_.get(); }

  // Whether the device's queue can present to this surface (vkGetPhysicalDeviceSurfaceSupportKHR).
  bool supported_by(const Device& device) const;
  VkSurfaceCapabilitiesKHR capabilities(const Device& device) const;
  std::vector<VkSurfaceFormatKHR> formats(const Device& device) const;
  std::vector<VkPresentModeKHR> present_modes(const Device& device) const;

 private:
  struct SurfaceDestroy {
    VkInstance instance = VK_NULL_HANDLE;
    void operator()(VkSurfaceKHR s) const noexcept { vkDestroySurfaceKHR(instance, s, nullptr); }
  };
  Handle<VkSurfaceKHR, SurfaceDestroy> surface_;
};

}  // namespace fcomb::vk
