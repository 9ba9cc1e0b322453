// Compute pipeline with its own PipelineLayout (N storage then M uniform buffers, compute push constants) and
// specialization constants; entry point "main" unless told otherwise.
#pragma once

#include "fcomb/vk/device.hpp"
#include "fcomb/vk/pipeline_layout.hpp"
#include "fcomb/vk/shader.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fcomb::vk {

// SpecConstants().add(0, 64u).add(1, 2.5f); values are stored as 4 bytes, as SPIR-V 32-bit constants expect.
class SpecConstants {
 public:
  SpecConstants& add(uint32_t id, uint32_t value);
  SpecConstants& add(uint32_t id, int32_t value);
  SpecConstants& add(uint32_t id, float value);
  SpecConstants& add(uint32_t id, bool value);  // as VkBool32
  // Doubles and other widths would silently truncate; spell the type (2.0f, 2u).
  template <typename T>
  SpecConstants& add(uint32_t id, T value) = delete;

  bool empty() const noexcept { return entries_.empty(); }
  std::size_t size() const noexcept { return entries_.size(); }
  // Points into this object: valid while it lives and is not modified.
  const VkSpecializationInfo* info() const noexcept;

 private:
  SpecConstants& add_bytes(uint32_t id, const void* value);

  std::vector<VkSpecializationMapEntry> entries_;
  std::vector<std::byte> data_;
  mutable VkSpecializationInfo info_{};
};

struct ComputePipelineDesc {
  uint32_t storage_buffers = 0;     // bindings 0 .. storage_buffers-1
  uint32_t uniform_buffers = 0;     // bindings storage_buffers .. storage_buffers+uniform_buffers-1
  uint32_t push_constant_size = 0;  // bytes, multiple of 4; 128 is the guaranteed minimum limit
  SpecConstants spec;
  uint32_t max_sets = 1;  // descriptor sets allocate_set() may hand out
  std::string entry_point = "main";
};

class ComputePipeline {
 public:
  ComputePipeline(const Device& device, const ShaderModule& shader, const ComputePipelineDesc& desc);

  VkPipeline handle() const noexcept { return pipeline_.get(); }
  VkPipelineLayout layout() const noexcept { return layout_.handle(); }
  VkDescriptorSetLayout set_layout() const noexcept { return layout_.set_layout(); }
  const ComputePipelineDesc& desc() const noexcept { return desc_; }

  // Allocates from the internal pool (at most desc.max_sets, freed with the pipeline) and writes the
  // bindings; counts must match the desc exactly.
  VkDescriptorSet allocate_set(const std::vector<BufferRange>& storage, const std::vector<BufferRange>& uniform = {});
  void update_set(VkDescriptorSet set, const std::vector<BufferRange>& storage,
                  const std::vector<BufferRange>& uniform = {}) const;

  // vkCmdBindPipeline + vkCmdBindDescriptorSets at set 0.
  void bind(VkCommandBuffer cb, VkDescriptorSet set) const;
  void push_constants(VkCommandBuffer cb, const void* data, uint32_t bytes, uint32_t offset = 0) const;
  template <typename T>
  void push(VkCommandBuffer cb, const T& data) const {
    push_constants(cb, &data, static_cast<uint32_t>(sizeof(T)));
  }
  // vkCmdDispatch with ceil(elements / local_size) groups in x; the shader must guard the tail.
  static void dispatch_1d(VkCommandBuffer cb, uint32_t elements, uint32_t local_size);

 private:
  std::vector<BufferRange> in_binding_order(const std::vector<BufferRange>& storage,
                                            const std::vector<BufferRange>& uniform) const;

  ComputePipelineDesc desc_;
  PipelineLayout layout_;
  DeviceHandle<VkPipeline, vkDestroyPipeline> pipeline_;
};

}  // namespace fcomb::vk
