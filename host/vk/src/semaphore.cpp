#include "fcomb/vk/semaphore.hpp"

#include "fcomb/vk/error.hpp"

namespace fcomb::vk {

Semaphore::Semaphore(const Device& device) {
  VkSemaphoreCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
  VkSemaphore s = VK_NULL_HANDLE;
  check(vkCreateSemaphore(device.handle(), &info, nullptr, &s), "vkCreateSemaphore");
  semaphore_ = make_device_handle<VkSemaphore, vkDestroySemaphore>(device.handle(), s);
}

}  // namespace fcomb::vk
