// Command pools, fences and the pipeline-barrier helpers for compute/transfer/host hand-offs.
// Device::submit_and_wait is built from these; the benchmark uses them to record once and submit many times.
#pragma once

#include "fcomb/vk/device.hpp"

#include <chrono>

namespace fcomb::vk {

class Fence {
 public:
  explicit Fence(const Device& device, bool signaled = false);
  VkFence handle() const noexcept { return fence_.get(); }
  // Throws Error "GPU timeout" on VK_TIMEOUT.
  void wait(std::chrono::milliseconds timeout = kDefaultGpuTimeout) const;
  void reset() const;
  // Drops ownership without destroying (the GPU may still signal it after a timeout).
  void leak() noexcept { fence_.release(); }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  DeviceHandle<VkFence, vkDestroyFence> fence_;
};

// Command buffers allocated here are freed with the pool.
class CommandPool {
 public:
  explicit CommandPool(const Device& device,
                       VkCommandPoolCreateFlags flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT);
  VkCommandPool handle() const noexcept { return pool_.get(); }
  VkCommandBuffer allocate() const;
  void reset() const;

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  DeviceHandle<VkCommandPool, vkDestroyCommandPool> pool_;
};

void begin(VkCommandBuffer command_buffer,
           VkCommandBufferUsageFlags usage = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT);
void end(VkCommandBuffer command_buffer);

// Global memory barriers (VkMemoryBarrier): enough for buffers, which is all compute I/O here.
namespace barrier {
void memory(VkCommandBuffer cb, VkPipelineStageFlags src_stage, VkAccessFlags src_access,
            VkPipelineStageFlags dst_stage, VkAccessFlags dst_access);
// Host-written inputs read by a shader. vkQueueSubmit already makes earlier host writes visible, so this
// is only documentation of intent there; it is required when the host write is ordered by an event instead.
void host_to_compute(VkCommandBuffer cb);
void transfer_to_compute(VkCommandBuffer cb);  // staging copy / fill -> shader read or write
void compute_to_compute(VkCommandBuffer cb);   // dispatch -> dependent dispatch
void compute_to_transfer(VkCommandBuffer cb);  // shader write -> copy source
void compute_to_host(VkCommandBuffer cb);      // shader write -> host read of a mappable buffer
void transfer_to_host(VkCommandBuffer cb);     // copy destination -> host read
// Readback through a staging buffer: compute_to_transfer before the copy, transfer_to_host after it.
// A fence wait alone does not make device writes visible to the host; the *_to_host barrier does.
}  // namespace barrier

}  // namespace fcomb::vk
