#include "fcomb/vk/buffer.hpp"

#include "fcomb/vk/commands.hpp"
#include "fcomb/vk/error.hpp"

#include <string>

namespace fcomb::vk {
namespace {

// Orders earlier device work on the buffer (any submission) before a staged copy or fill touches it.
void before_transfer(VkCommandBuffer cb) {
  barrier::memory(cb, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_ACCESS_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                  VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_TRANSFER_WRITE_BIT);
}

// Makes the transfer result available to whatever runs next, shaders or copies.
void after_transfer(VkCommandBuffer cb) {
  barrier::memory(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                  VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT);
}

}  // namespace

Buffer::Buffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, VkMemoryPropertyFlags required,
               VkMemoryPropertyFlags preferred, bool map)
    : device_(device.handle()), size_(size), usage_(usage) {
  if (size == 0) {
    throw Error("Buffer: size must be greater than zero");
  }
  VkBufferCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer buffer = VK_NULL_HANDLE;
  check(vkCreateBuffer(device_, &info, nullptr, &buffer), "vkCreateBuffer");
  buffer_ = make_device_handle<VkBuffer, vkDestroyBuffer>(device_, buffer);

  VkMemoryRequirements req{};
  vkGetBufferMemoryRequirements(device_, buffer, &req);
  auto type = device.find_memory_type(req.memoryTypeBits, required | preferred);
  if (!type) {
    type = device.find_memory_type(req.memoryTypeBits, required);
  }
  if (!type) {
    throw Error("Buffer: no memory type with property flags 0x" + std::to_string(required) + " in memoryTypeBits 0x" +
                    std::to_string(req.memoryTypeBits) + " on '" + device.info().name + "'",
                VK_ERROR_OUT_OF_DEVICE_MEMORY);
  }
  memory_type_ = *type;
  flags_ = device.memory_properties().memoryTypes[memory_type_].propertyFlags;

  VkMemoryAllocateInfo alloc{};
  alloc.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = memory_type_;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  check(vkAllocateMemory(device_, &alloc, nullptr, &memory), "vkAllocateMemory");
  memory_ = make_device_handle<VkDeviceMemory, vkFreeMemory>(device_, memory);
  check(vkBindBufferMemory(device_, buffer, memory, 0), "vkBindBufferMemory");

  if (map && (flags_ & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)) {
    void* ptr = nullptr;
    check(vkMapMemory(device_, memory, 0, VK_WHOLE_SIZE, 0, &ptr), "vkMapMemory");
    mapped_ = static_cast<std::byte*>(ptr);
  }
}

Buffer Buffer::host_visible(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage) {
  return Buffer(device, size, usage, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT,
                VK_MEMORY_PROPERTY_HOST_COHERENT_BIT | VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
}

Buffer Buffer::device_local(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage) {
  return Buffer(device, size, usage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
}

void Buffer::check_range(VkDeviceSize bytes, VkDeviceSize offset, const char* what) const {
  if (offset > size_ || bytes > size_ - offset) {
    throw Error(std::string("Buffer::") + what + ": " + std::to_string(bytes) + " bytes at offset " +
                std::to_string(offset) + " exceed the buffer size " + std::to_string(size_));
  }
}

void Buffer::write_bytes(const void* data, VkDeviceSize bytes, VkDeviceSize offset) {
  check_range(bytes, offset, "write");
  if (!host_visible()) {
    throw Error("Buffer::write: memory is not host visible (use upload)");
  }
  if (bytes == 0) return;
  std::memcpy(mapped_ + offset, data, static_cast<std::size_t>(bytes));
  if (!host_coherent()) {
    // Whole-allocation ranges sidestep nonCoherentAtomSize alignment rules.
    VkMappedMemoryRange range{};
    range.sType = VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE;
    range.memory = memory_.get();
    range.offset = 0;
    range.size = VK_WHOLE_SIZE;
    check(vkFlushMappedMemoryRanges(device_, 1, &range), "vkFlushMappedMemoryRanges");
  }
}

void Buffer::read_bytes(void* data, VkDeviceSize bytes, VkDeviceSize offset) const {
  check_range(bytes, offset, "read");
  if (!host_visible()) {
    throw Error("Buffer::read: memory is not host visible (use download)");
  }
  if (bytes == 0) return;
  if (!host_coherent()) {
    VkMappedMemoryRange range{};
    range.sType = VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE;
    range.memory = memory_.get();
    range.offset = 0;
    range.size = VK_WHOLE_SIZE;
    check(vkInvalidateMappedMemoryRanges(device_, 1, &range), "vkInvalidateMappedMemoryRanges");
  }
  std::memcpy(data, mapped_ + offset, static_cast<std::size_t>(bytes));
}

void Buffer::upload_bytes(const Device& device, const void* data, VkDeviceSize bytes, VkDeviceSize offset) {
  if (host_visible()) {
    write_bytes(data, bytes, offset);
    return;
  }
  check_range(bytes, offset, "upload");
  if (bytes == 0) return;
  if (!(usage_ & VK_BUFFER_USAGE_TRANSFER_DST_BIT)) {
    throw Error("Buffer::upload: device-local buffer lacks VK_BUFFER_USAGE_TRANSFER_DST_BIT");
  }
  Buffer staging = host_visible(device, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  staging.write_bytes(data, bytes);
  device.submit_and_wait([&](VkCommandBuffer cb) {
    before_transfer(cb);
    VkBufferCopy region{0, offset, bytes};
    vkCmdCopyBuffer(cb, staging.handle(), handle(), 1, &region);
    after_transfer(cb);
  });
}

void Buffer::download_bytes(const Device& device, void* data, VkDeviceSize bytes, VkDeviceSize offset) const {
  if (host_visible()) {
    read_bytes(data, bytes, offset);
    return;
  }
  check_range(bytes, offset, "download");
  if (bytes == 0) return;
  if (!(usage_ & VK_BUFFER_USAGE_TRANSFER_SRC_BIT)) {
    throw Error("Buffer::download: device-local buffer lacks VK_BUFFER_USAGE_TRANSFER_SRC_BIT");
  }
  Buffer staging = host_visible(device, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  device.submit_and_wait([&](VkCommandBuffer cb) {
    before_transfer(cb);
    VkBufferCopy region{offset, 0, bytes};
    vkCmdCopyBuffer(cb, handle(), staging.handle(), 1, &region);
    barrier::transfer_to_host(cb);
  });
  staging.read_bytes(data, bytes);
}

void Buffer::fill_words(const Device& device, uint32_t word) {
  if (host_visible()) {
    fill(word);
    return;
  }
  if (!(usage_ & VK_BUFFER_USAGE_TRANSFER_DST_BIT)) {
    throw Error("Buffer::fill_words: device-local buffer lacks VK_BUFFER_USAGE_TRANSFER_DST_BIT");
  }
  device.submit_and_wait([&](VkCommandBuffer cb) {
    before_transfer(cb);
    vkCmdFillBuffer(cb, handle(), 0, VK_WHOLE_SIZE, word);
    after_transfer(cb);
  });
}

}  // namespace fcomb::vk
