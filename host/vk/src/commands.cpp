#include "fcomb/vk/commands.hpp"

#include "fcomb/vk/error.hpp"

#include <string>

namespace fcomb::vk {
namespace {

uint64_t to_ns(std::chrono::milliseconds timeout) {
  return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(timeout).count());
}

void wait_fence(VkDevice device, VkFence fence, std::chrono::milliseconds timeout) {
  const VkResult r = vkWaitForFences(device, 1, &fence, VK_TRUE, to_ns(timeout));
  if (r == VK_TIMEOUT) {
    throw Error("vkWaitForFences failed: GPU timeout after " + std::to_string(timeout.count()) + " ms (VK_TIMEOUT)",
                VK_TIMEOUT);
  }
  check(r, "vkWaitForFences");
}

}  // namespace

Fence::Fence(const Device& device, bool signaled) : device_(device.handle()) {
  VkFenceCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
  info.flags = signaled ? VK_FENCE_CREATE_SIGNALED_BIT : 0;
  VkFence fence = VK_NULL_HANDLE;
  check(vkCreateFence(device_, &info, nullptr, &fence), "vkCreateFence");
  fence_ = make_device_handle<VkFence, vkDestroyFence>(device_, fence);
}

void Fence::wait(std::chrono::milliseconds timeout) const { wait_fence(device_, handle(), timeout); }

void Fence::reset() const {
  VkFence fence = handle();
  check(vkResetFences(device_, 1, &fence), "vkResetFences");
}

CommandPool::CommandPool(const Device& device, VkCommandPoolCreateFlags flags) : device_(device.handle()) {
  VkCommandPoolCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
  info.flags = flags;
  info.queueFamilyIndex = device.queue_family();
  VkCommandPool pool = VK_NULL_HANDLE;
  check(vkCreateCommandPool(device_, &info, nullptr, &pool), "vkCreateCommandPool");
  pool_ = make_device_handle<VkCommandPool, vkDestroyCommandPool>(device_, pool);
}

VkCommandBuffer CommandPool::allocate() const {
  VkCommandBufferAllocateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
  info.commandPool = handle();
  info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  info.commandBufferCount = 1;
  VkCommandBuffer cb = VK_NULL_HANDLE;
  check(vkAllocateCommandBuffers(device_, &info, &cb), "vkAllocateCommandBuffers");
  return cb;
}

void CommandPool::reset() const { check(vkResetCommandPool(device_, handle(), 0), "vkResetCommandPool"); }

void begin(VkCommandBuffer command_buffer, VkCommandBufferUsageFlags usage) {
  VkCommandBufferBeginInfo info{};
  info.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  info.flags = usage;
  check(vkBeginCommandBuffer(command_buffer, &info), "vkBeginCommandBuffer");
}

void end(VkCommandBuffer command_buffer) { check(vkEndCommandBuffer(command_buffer), "vkEndCommandBuffer"); }

void Device::submit_and_wait(const std::function<void(VkCommandBuffer)>& record,
                             std::chrono::milliseconds timeout) const {
  VkCommandBufferAllocateInfo alloc{};
  alloc.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
  alloc.commandPool = one_shot_pool_.get();
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VkCommandBuffer cb = VK_NULL_HANDLE;
  check(vkAllocateCommandBuffers(handle(), &alloc, &cb), "vkAllocateCommandBuffers");

  struct CommandBufferFree {
    VkDevice device;
    VkCommandPool pool;
    void operator()(VkCommandBuffer c) const noexcept { vkFreeCommandBuffers(device, pool, 1, &c); }
  };
  Handle<VkCommandBuffer, CommandBufferFree> owned(cb, CommandBufferFree{handle(), one_shot_pool_.get()});

  begin(cb);
  record(cb);
  end(cb);
  Fence fence(*this);
  submit(cb, fence.handle());
  try {
    fence.wait(timeout);
  } catch (const Error& e) {
    if (e.result() == VK_TIMEOUT) {
      // Destroying a pending command buffer or fence is undefined; leak both, the device is unusable anyway.
      owned.release();
      fence.leak();
    }
    throw;
  }
}

namespace barrier {

void memory(VkCommandBuffer cb, VkPipelineStageFlags src_stage, VkAccessFlags src_access,
            VkPipelineStageFlags dst_stage, VkAccessFlags dst_access) {
  VkMemoryBarrier b{};
  b.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER;
  b.srcAccessMask = src_access;
  b.dstAccessMask = dst_access;
  vkCmdPipelineBarrier(cb, src_stage, dst_stage, 0, 1, &b, 0, nullptr, 0, nullptr);
}

void host_to_compute(VkCommandBuffer cb) {
  memory(cb, VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_WRITE_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
         VK_ACCESS_SHADER_READ_BIT);
}

void transfer_to_compute(VkCommandBuffer cb) {
  memory(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
         VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
}

void compute_to_compute(VkCommandBuffer cb) {
  memory(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
         VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
}

void compute_to_transfer(VkCommandBuffer cb) {
  memory(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
         VK_ACCESS_TRANSFER_READ_BIT);
}

void compute_to_host(VkCommandBuffer cb) {
  memory(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT, VK_PIPELINE_STAGE_HOST_BIT,
         VK_ACCESS_HOST_READ_BIT);
}

void transfer_to_host(VkCommandBuffer cb) {
  memory(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_HOST_BIT,
         VK_ACCESS_HOST_READ_BIT);
}

}  // namespace barrier
}  // namespace fcomb::vk
