// The descriptor-set layout, pipeline layout and descriptor pool every fcomb pipeline is built on (set 0, one
// uniform or storage buffer per binding, at most one push-constant range): the one place that code lives, used by
// ComputePipeline (which owns one) and by graphics pipelines (which share one).
#pragma once

#include "fcomb/vk/buffer.hpp"
#include "fcomb/vk/device.hpp"

#include <cstdint>
#include <vector>

namespace fcomb::vk {

// One buffer binding; range VK_WHOLE_SIZE binds from offset to the end.
struct BufferRange {
  BufferRange(const Buffer& b) noexcept : buffer(b.handle()) {}  // NOLINT: implicit by design
  BufferRange(VkBuffer b, VkDeviceSize o = 0, VkDeviceSize r = VK_WHOLE_SIZE) noexcept
      : buffer(b), offset(o), range(r) {}
  VkBuffer buffer;
  VkDeviceSize offset = 0;
  VkDeviceSize range = VK_WHOLE_SIZE;
};

struct DescriptorBinding {
  VkDescriptorType type = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;  // uniform or storage buffer
  VkShaderStageFlags stages = VK_SHADER_STAGE_ALL_GRAPHICS;
};

// A combined image sampler: an image view in SHADER_READ_ONLY_OPTIMAL and the sampler to read it with.
struct SampledImage {
  VkImageView view = VK_NULL_HANDLE;
  VkSampler sampler = VK_NULL_HANDLE;
};

struct PipelineLayoutDesc {
  std::vector<DescriptorBinding> bindings;  // binding i = bindings[i], one descriptor each, set 0
  uint32_t push_constant_size = 0;          // bytes, multiple of 4, at most maxPushConstantsSize
  VkShaderStageFlags push_constant_stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  uint32_t max_sets = 1;
  // Set 1, when image_bindings > 0: that many COMBINED_IMAGE_SAMPLER bindings for the fragment stage, with a pool
  // for max_image_sets of them (one per textured material, say).
  uint32_t image_bindings = 0;
  uint32_t max_image_sets = 0;
};

// Descriptor-set layout + pipeline layout + a pool for its sets. Graphics pipelines that differ only in
// specialization constants share one; a ComputePipeline owns one.
class PipelineLayout {
 public:
  PipelineLayout(const Device& device, const PipelineLayoutDesc& desc);
  VkPipelineLayout handle() const noexcept { return layout_.get(); }
  VkDescriptorSetLayout set_layout() const noexcept { return set_layout_.get(); }
  const PipelineLayoutDesc& desc() const noexcept { return desc_; }

  // One buffer per binding, in binding order.
  VkDescriptorSet allocate_set(const std::vector<BufferRange>& buffers);
  void update_set(VkDescriptorSet set, const std::vector<BufferRange>& buffers) const;
  void bind_set(VkCommandBuffer cb, VkDescriptorSet set,
                VkPipelineBindPoint bind_point = VK_PIPELINE_BIND_POINT_GRAPHICS) const;
  // Set 1: one sampled image per image binding, in binding order; bound to the graphics bind point.
  VkDescriptorSet allocate_image_set(const std::vector<SampledImage>& images);
  void bind_image_set(VkCommandBuffer cb, VkDescriptorSet set) const;
  void push_constants(VkCommandBuffer cb, const void* data, uint32_t bytes, uint32_t offset = 0) const;
  template <typename T>
  void push(VkCommandBuffer cb, const T& data) const {
    push_constants(cb, &data, static_cast<uint32_t>(sizeof(T)));
  }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  PipelineLayoutDesc desc_;
  uint32_t sets_allocated_ = 0;
  uint32_t image_sets_allocated_ = 0;
  DeviceHandle<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout> set_layout_;
  DeviceHandle<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout> image_set_layout_;
  DeviceHandle<VkPipelineLayout, vkDestroyPipelineLayout> layout_;
  DeviceHandle<VkDescriptorPool, vkDestroyDescriptorPool> pool_;
  DeviceHandle<VkDescriptorPool, vkDestroyDescriptorPool> image_pool_;
};

}  // namespace fcomb::vk
