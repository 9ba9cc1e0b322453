// Timestamp query pool: reset, write around GPU work, read back in nanoseconds.
// Used by the benchmark; tick-to-ns conversion uses timestampPeriod and masks to timestampValidBits.
#pragma once

#include "fcomb/vk/device.hpp"

#include <cstdint>
#include <vector>

namespace fcomb::vk {

class TimestampQueries {
 public:
  // Throws Error when the device's queue has timestampValidBits == 0 (no timestamp support).
  TimestampQueries(const Device& device, uint32_t count);

  uint32_t count() const noexcept { return count_; }
  VkQueryPool handle() const noexcept { return pool_.get(); }

  // Queries start undefined and must be reset before each write: record reset() first in the same
  // command buffer (outside any render pass), or call reset_host() with hostQueryReset enabled.
  void reset(VkCommandBuffer cb) const;
  void reset_host() const;
  void write(VkCommandBuffer cb, uint32_t index,
             VkPipelineStageFlagBits stage = VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT) const;

  // All `count` queries must have been written by completed submissions; Error otherwise.
  std::vector<uint64_t> read_ticks() const;
  // Elapsed ns from query `from` to query `to`, wrap-safe within timestampValidBits.
  double elapsed_ns(const std::vector<uint64_t>& ticks, uint32_t from, uint32_t to) const;
  // ns relative to query 0.
  std::vector<double> read_ns() const;

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  uint32_t count_ = 0;
  uint64_t mask_ = 0;
  double period_ns_ = 1.0;
  PFN_vkResetQueryPool reset_fn_ = nullptr;
  DeviceHandle<VkQueryPool, vkDestroyQueryPool> pool_;
};

}  // namespace fcomb::vk
