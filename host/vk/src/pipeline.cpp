#include "fcomb/vk/pipeline.hpp"

#include "fcomb/vk/error.hpp"

#include <algorithm>
#include <cstring>

namespace fcomb::vk {

SpecConstants& SpecConstants::add(uint32_t id, uint32_t value) { return add_bytes(id, &value); }
SpecConstants& SpecConstants::add(uint32_t id, int32_t value) { return add_bytes(id, &value); }
SpecConstants& SpecConstants::add(uint32_t id, float value) { return add_bytes(id, &value); }
SpecConstants& SpecConstants::add(uint32_t id, bool value) {
  const VkBool32 b = value ? VK_TRUE : VK_FALSE;
  return add_bytes(id, &b);
}

SpecConstants& SpecConstants::add_bytes(uint32_t id, const void* value) {
  if (std::any_of(entries_.begin(), entries_.end(), [&](const auto& e) { return e.constantID == id; })) {
    throw Error("SpecConstants: constant_id " + std::to_string(id) + " added twice");
  }
  const auto offset = static_cast<uint32_t>(data_.size());
  data_.resize(data_.size() + 4);
  std::memcpy(data_.data() + offset, value, 4);
  entries_.push_back({id, offset, 4});
  return *this;
}

const VkSpecializationInfo* SpecConstants::info() const noexcept {
  if (entries_.empty()) return nullptr;
  // Rebuilt on demand because copies and moves would leave stored pointers aimed at the old vectors.
  info_.mapEntryCount = static_cast<uint32_t>(entries_.size());
  info_.pMapEntries = entries_.data();
  info_.dataSize = data_.size();
  info_.pData = data_.data();
  return &info_;
}

namespace {

PipelineLayoutDesc compute_layout_desc(const ComputePipelineDesc& desc) {
  PipelineLayoutDesc d;
  for (uint32_t i = 0; i < desc.storage_buffers + desc.uniform_buffers; ++i) {
    d.bindings.push_back(
        {i < desc.storage_buffers ? VK_DESCRIPTOR_TYPE_STORAGE_BUFFER : VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
         VK_SHADER_STAGE_COMPUTE_BIT});
  }
  d.push_constant_size = desc.push_constant_size;
  d.push_constant_stages = VK_SHADER_STAGE_COMPUTE_BIT;
  d.max_sets = desc.max_sets;
  return d;
}

}  // namespace

ComputePipeline::ComputePipeline(const Device& device, const ShaderModule& shader, const ComputePipelineDesc& desc)
    : desc_(desc), layout_(device, compute_layout_desc(desc)) {
  VkComputePipelineCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO;
  info.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = shader.handle();
  info.stage.pName = desc_.entry_point.c_str();
  info.stage.pSpecializationInfo = desc_.spec.info();
  info.layout = layout_.handle();
  VkPipeline pipeline = VK_NULL_HANDLE;
  check(vkCreateComputePipelines(device.handle(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline),
        "vkCreateComputePipelines");
  pipeline_ = make_device_handle<VkPipeline, vkDestroyPipeline>(device.handle(), pipeline);
}

std::vector<BufferRange> ComputePipeline::in_binding_order(const std::vector<BufferRange>& storage,
                                                           const std::vector<BufferRange>& uniform) const {
  if (storage.size() != desc_.storage_buffers || uniform.size() != desc_.uniform_buffers) {
    throw Error("ComputePipeline: got " + std::to_string(storage.size()) + " storage + " +
                std::to_string(uniform.size()) + " uniform buffers, layout has " +
                std::to_string(desc_.storage_buffers) + " + " + std::to_string(desc_.uniform_buffers));
  }
  std::vector<BufferRange> all = storage;
  all.insert(all.end(), uniform.begin(), uniform.end());
  return all;
}

VkDescriptorSet ComputePipeline::allocate_set(const std::vector<BufferRange>& storage,
                                              const std::vector<BufferRange>& uniform) {
  return layout_.allocate_set(in_binding_order(storage, uniform));
}

void ComputePipeline::update_set(VkDescriptorSet set, const std::vector<BufferRange>& storage,
                                 const std::vector<BufferRange>& uniform) const {
  layout_.update_set(set, in_binding_order(storage, uniform));
}

void ComputePipeline::bind(VkCommandBuffer cb, VkDescriptorSet set) const {
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, handle());
  if (set != VK_NULL_HANDLE) {
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, layout(), 0, 1, &set, 0, nullptr);
  }
}

void ComputePipeline::push_constants(VkCommandBuffer cb, const void* data, uint32_t bytes, uint32_t offset) const {
  layout_.push_constants(cb, data, bytes, offset);
}

void ComputePipeline::dispatch_1d(VkCommandBuffer cb, uint32_t elements, uint32_t local_size) {
  if (local_size == 0) {
    throw Error("ComputePipeline::dispatch_1d: local_size must be > 0");
  }
  vkCmdDispatch(cb, (elements + local_size - 1) / local_size, 1, 1);
}

}  // namespace fcomb::vk
