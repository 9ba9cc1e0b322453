// Logical device with one GRAPHICS|COMPUTE (else COMPUTE) queue and only the features the caller asked for.
// Owns a transient command pool so one-shot work (submit_and_wait, staging copies) needs no extra objects.
#pragma once

#include "fcomb/vk/handle.hpp"
#include "fcomb/vk/instance.hpp"
#include "fcomb/vk/physical_device.hpp"

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fcomb::vk {

struct DeviceFeatures {
  bool shader_float16 = false;               // VkPhysicalDeviceShaderFloat16Int8Features::shaderFloat16
  bool storage_buffer_16bit_access = false;  // VkPhysicalDevice16BitStorageFeatures::storageBuffer16BitAccess
  bool host_query_reset = false;             // VkPhysicalDeviceHostQueryResetFeatures::hostQueryReset
};

struct DeviceOptions {
  std::string selector;  // see select_device(); empty = first conformant device
  DeviceFeatures features;
  // Further device extensions (the viewer: VK_KHR_swapchain); throws Error naming one the device lacks.
  std::vector<std::string> extensions;
};

// Which of DeviceFeatures the physical device supports (the same query Device uses before enabling).
DeviceFeatures supported_features(const Instance& instance, const PhysicalDeviceInfo& device);

// The Vulkan name of the first feature `requested` asks for and `supported` lacks (e.g. "shaderFloat16"), or
// nullopt when every requested one is there; Device's constructor throws with this name.
std::optional<std::string> first_missing_feature(const DeviceFeatures& requested, const DeviceFeatures& supported);

inline constexpr std::chrono::milliseconds kDefaultGpuTimeout{60'000};

// The Instance must outlive the Device, and the Device every object created from it.
// Not thread-safe: the queue and the internal command pool need external synchronization.
class Device {
 public:
  explicit Device(const Instance& instance, const DeviceOptions& options = {});
  Device(Device&&) noexcept = default;
  Device& operator=(Device&& other) noexcept;
  ~Device();

  VkDevice handle() const noexcept { return device_.get(); }
  VkPhysicalDevice physical_device() const noexcept { return info_.handle; }
  VkQueue queue() const noexcept { return queue_; }
  uint32_t queue_family() const noexcept { return queue_family_; }
  bool queue_has_graphics() const noexcept { return queue_has_graphics_; }

  const PhysicalDeviceInfo& info() const noexcept { return info_; }
  const VkPhysicalDeviceProperties& properties() const noexcept { return properties_; }
  const VkPhysicalDeviceLimits& limits() const noexcept { return properties_.limits; }
  const VkPhysicalDeviceMemoryProperties& memory_properties() const noexcept { return memory_; }
  const DeviceFeatures& enabled_features() const noexcept { return features_; }
  // min(instance, device) API version: what may actually be used on this device.
  uint32_t api_version() const noexcept { return api_version_; }
  float timestamp_period() const noexcept { return properties_.limits.timestampPeriod; }  // ns per tick
  uint32_t timestamp_valid_bits() const noexcept { return timestamp_valid_bits_; }        // of the chosen queue

  // First memory type index in memoryTypeBits having all `required` flags; nullopt if none.
  std::optional<uint32_t> find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags required) const noexcept;

  // Records with `record` into a fresh one-time command buffer, submits, waits on a fence.
  // Throws Error "GPU timeout" after `timeout`; the device should then be considered lost.
  void submit_and_wait(const std::function<void(VkCommandBuffer)>& record,
                       std::chrono::milliseconds timeout = kDefaultGpuTimeout) const;
  // Submits an already recorded command buffer; `fence` may be VK_NULL_HANDLE.
  void submit(VkCommandBuffer command_buffer, VkFence fence) const;
  void wait_idle() const;

  // vkResetQueryPool (1.2) or vkResetQueryPoolEXT; null unless host_query_reset was enabled.
  PFN_vkResetQueryPool reset_query_pool_fn() const noexcept { return reset_query_pool_; }

 private:
  struct DeviceDestroy {
    void operator()(VkDevice device) const noexcept { vkDestroyDevice(device, nullptr); }
  };

  PhysicalDeviceInfo info_;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_{};
  DeviceFeatures features_;
  uint32_t api_version_ = 0;
  uint32_t queue_family_ = 0;
  bool queue_has_graphics_ = false;
  uint32_t timestamp_valid_bits_ = 0;
  VkQueue queue_ = VK_NULL_HANDLE;
  PFN_vkResetQueryPool reset_query_pool_ = nullptr;
  Handle<VkDevice, DeviceDestroy> device_;
  DeviceHandle<VkCommandPool, vkDestroyCommandPool> one_shot_pool_;  // after device_: destroyed first
};

}  // namespace fcomb::vk
