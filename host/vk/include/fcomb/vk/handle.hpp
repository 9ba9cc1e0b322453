// Move-only owner for one Vulkan handle plus the deleter that knows its parent.
// All fcomb::vk wrappers store their objects in these so destruction order and moves are uniform.
#pragma once

#include <vulkan/vulkan.h>

#include <utility>

namespace fcomb::vk {

template <typename T, typename Deleter>
class Handle {
 public:
  Handle() = default;
  Handle(T handle, Deleter deleter) noexcept : handle_(handle), deleter_(std::move(deleter)) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept
      : handle_(std::exchange(other.handle_, T{VK_NULL_HANDLE})), deleter_(std::move(other.deleter_)) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      handle_ = std::exchange(other.handle_, T{VK_NULL_HANDLE});
      deleter_ = std::move(other.deleter_);
    }
    return *this;
  }
  ~Handle() { reset(); }

  T get() const noexcept { return handle_; }
  explicit operator bool() const noexcept { return handle_ != T{VK_NULL_HANDLE}; }

  void reset() noexcept {
    if (handle_ != T{VK_NULL_HANDLE}) {
      deleter_(handle_);
      handle_ = T{VK_NULL_HANDLE};
    }
  }

  // Gives up ownership without destroying; used when the GPU may still be using the object (timeouts).
  T release() noexcept { return std::exchange(handle_, T{VK_NULL_HANDLE}); }

 private:
  T handle_{VK_NULL_HANDLE};
  Deleter deleter_{};
};

// Deleter for objects destroyed with vkDestroyXxx(VkDevice, T, allocator).
template <typename T, auto Destroy>
struct DeviceDeleter {
  VkDevice device = VK_NULL_HANDLE;
  void operator()(T handle) const noexcept { Destroy(device, handle, nullptr); }
};

template <typename T, auto Destroy>
using DeviceHandle = Handle<T, DeviceDeleter<T, Destroy>>;

template <typename T, auto Destroy>
DeviceHandle<T, Destroy> make_device_handle(VkDevice device, T handle) noexcept {
  return DeviceHandle<T, Destroy>(handle, DeviceDeleter<T, Destroy>{device});
}

}  // namespace fcomb::vk
