// Binary semaphore: the GPU-side hand-off between swapchain acquire, the submission and present.
#pragma once

#include "fcomb/vk/device.hpp"

namespace fcomb::vk {

class Semaphore {
 public:
  explicit Semaphore(const Device& device);
  VkSemaphore handle() const noexcept { return semaphore_.get(); }

 private:
  DeviceHandle<VkSemaphore, vkDestroySemaphore> semaphore_;
};

}  // namespace fcomb::vk
