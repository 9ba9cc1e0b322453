// VkBuffer with its own VkDeviceMemory, persistently mapped when host visible.
// upload/download/fill work on any memory type: directly when mappable, through a staging copy otherwise.
#pragma once

#include "fcomb/vk/device.hpp"

#include <cstddef>
#include <cstring>
#include <ranges>
#include <span>
#include <type_traits>
#include <vector>

namespace fcomb::vk {

class Buffer {
 public:
  // Memory type: first index matching memoryTypeBits with required|preferred flags, else with required
  // flags only; throws Error when neither exists. One allocation per buffer (fine below a few thousand).
  // map = false treats host-visible memory as device-only, forcing the staging paths (tests them on
  // lavapipe, whose only memory type is host visible, and mimics a discrete GPU).
  Buffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, VkMemoryPropertyFlags required,
         VkMemoryPropertyFlags preferred = 0, bool map = true);

  // HOST_VISIBLE required, HOST_COHERENT|HOST_CACHED preferred (cached: fast host reads of results).
  static Buffer host_visible(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage);
  // DEVICE_LOCAL required; TRANSFER_SRC|TRANSFER_DST added so upload/download/fill can stage.
  static Buffer device_local(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage);

  VkBuffer handle() const noexcept { return buffer_.get(); }
  VkDeviceSize size() const noexcept { return size_; }
  VkBufferUsageFlags usage() const noexcept { return usage_; }
  uint32_t memory_type() const noexcept { return memory_type_; }
  VkMemoryPropertyFlags memory_flags() const noexcept { return flags_; }
  bool host_visible() const noexcept { return mapped_ != nullptr; }
  bool host_coherent() const noexcept { return (flags_ & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0; }
  std::byte* mapped() const noexcept { return mapped_; }

  // Host-visible only (Error otherwise). Writes flush, reads invalidate, when memory is non-coherent.
  void write_bytes(const void* data, VkDeviceSize bytes, VkDeviceSize offset = 0);
  void read_bytes(void* data, VkDeviceSize bytes, VkDeviceSize offset = 0) const;

  template <typename T>
  void write(std::span<const T> data, VkDeviceSize offset = 0) {
    static_assert(std::is_trivially_copyable_v<T>);
    write_bytes(data.data(), data.size_bytes(), offset);
  }
  template <std::ranges::contiguous_range R>
  void write(const R& range, VkDeviceSize offset = 0) {
    write(std::span<const std::ranges::range_value_t<R>>(std::ranges::data(range), std::ranges::size(range)), offset);
  }
  // count = 0 reads every whole T in the buffer after `offset`.
  template <typename T>
  std::vector<T> read(std::size_t count = 0, VkDeviceSize offset = 0) const {
    static_assert(std::is_trivially_copyable_v<T>);
    std::vector<T> out(count != 0 ? count : element_count<T>(offset));
    read_bytes(out.data(), out.size() * sizeof(T), offset);
    return out;
  }
  // Repeats `value` over the whole buffer from the host (host-visible only).
  template <typename T>
  void fill(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    std::vector<T> pattern(element_count<T>(0), value);
    write(std::span<const T>(pattern));
  }

  // Any memory type. Staged transfers go through submit_and_wait, so these block.
  void upload_bytes(const Device& device, const void* data, VkDeviceSize bytes, VkDeviceSize offset = 0);
  void download_bytes(const Device& device, void* data, VkDeviceSize bytes, VkDeviceSize offset = 0) const;
  // Sets every 32-bit word (vkCmdFillBuffer when not mappable); sentinels such as 0x7fc00001.
  void fill_words(const Device& device, uint32_t word);

  template <typename T>
  void upload(const Device& device, std::span<const T> data, VkDeviceSize offset = 0) {
    static_assert(std::is_trivially_copyable_v<T>);
    upload_bytes(device, data.data(), data.size_bytes(), offset);
  }
  template <std::ranges::contiguous_range R>
  void upload(const Device& device, const R& range, VkDeviceSize offset = 0) {
    upload(device, std::span<const std::ranges::range_value_t<R>>(std::ranges::data(range), std::ranges::size(range)),
           offset);
  }
  template <typename T>
  std::vector<T> download(const Device& device, std::size_t count = 0, VkDeviceSize offset = 0) const {
    static_assert(std::is_trivially_copyable_v<T>);
    std::vector<T> out(count != 0 ? count : element_count<T>(offset));
    download_bytes(device, out.data(), out.size() * sizeof(T), offset);
    return out;
  }

 private:
  template <typename T>
  std::size_t element_count(VkDeviceSize offset) const noexcept {
    return offset >= size_ ? 0 : static_cast<std::size_t>((size_ - offset) / sizeof(T));
  }
  void check_range(VkDeviceSize bytes, VkDeviceSize offset, const char* what) const;

  VkDevice device_ = VK_NULL_HANDLE;
  VkDeviceSize size_ = 0;
  VkBufferUsageFlags usage_ = 0;
  uint32_t memory_type_ = 0;
  VkMemoryPropertyFlags flags_ = 0;
  std::byte* mapped_ = nullptr;
  DeviceHandle<VkDeviceMemory, vkFreeMemory> memory_;  // freeing also unmaps
  DeviceHandle<VkBuffer, vkDestroyBuffer> buffer_;
};

}  // namespace fcomb::vk
