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

ComputePipeline::ComputePipeline(const Device& device, const ShaderModule& shader, const ComputePipelineDesc& desc)
    : device_(device.handle()), desc_(desc) {
    if (desc.push_constant_size % 4 != 0) {
        throw Error("ComputePipeline: push_constant_size must be a multiple of 4");
    }
    if (desc.push_constant_size > device.limits().maxPushConstantsSize) {
        throw Error("ComputePipeline: push_constant_size " + std::to_string(desc.push_constant_size) +
                    " exceeds maxPushConstantsSize " + std::to_string(device.limits().maxPushConstantsSize));
    }

    std::vector<VkDescriptorSetLayoutBinding> bindings;
    for (uint32_t i = 0; i < desc.storage_buffers + desc.uniform_buffers; ++i) {
        VkDescriptorSetLayoutBinding b{};
        b.binding = i;
        b.descriptorType =
            i < desc.storage_buffers ? VK_DESCRIPTOR_TYPE_STORAGE_BUFFER : VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        b.descriptorCount = 1;
        b.stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
        bindings.push_back(b);
    }
    VkDescriptorSetLayoutCreateInfo set_info{};
    set_info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
    set_info.bindingCount = static_cast<uint32_t>(bindings.size());
    set_info.pBindings = bindings.data();
    VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
    check(vkCreateDescriptorSetLayout(device_, &set_info, nullptr, &set_layout), "vkCreateDescriptorSetLayout");
    set_layout_ = make_device_handle<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>(device_, set_layout);

    VkPushConstantRange push{};
    push.stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
    push.size = desc.push_constant_size;
    VkPipelineLayoutCreateInfo layout_info{};
    layout_info.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
    layout_info.setLayoutCount = 1;
    layout_info.pSetLayouts = &set_layout;
    layout_info.pushConstantRangeCount = desc.push_constant_size > 0 ? 1 : 0;
    layout_info.pPushConstantRanges = &push;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    check(vkCreatePipelineLayout(device_, &layout_info, nullptr, &layout), "vkCreatePipelineLayout");
    layout_ = make_device_handle<VkPipelineLayout, vkDestroyPipelineLayout>(device_, layout);

    // Zero-count pool sizes are invalid, and a pool is pointless for a binding-free shader.
    std::vector<VkDescriptorPoolSize> sizes;
    if (desc.storage_buffers > 0) sizes.push_back({VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, desc.storage_buffers * desc.max_sets});
    if (desc.uniform_buffers > 0) sizes.push_back({VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, desc.uniform_buffers * desc.max_sets});
    if (!sizes.empty() && desc.max_sets > 0) {
        VkDescriptorPoolCreateInfo pool_info{};
        pool_info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
        pool_info.maxSets = desc.max_sets;
        pool_info.poolSizeCount = static_cast<uint32_t>(sizes.size());
        pool_info.pPoolSizes = sizes.data();
        VkDescriptorPool pool = VK_NULL_HANDLE;
        check(vkCreateDescriptorPool(device_, &pool_info, nullptr, &pool), "vkCreateDescriptorPool");
        pool_ = make_device_handle<VkDescriptorPool, vkDestroyDescriptorPool>(device_, pool);
    }

    VkComputePipelineCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO;
    info.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = shader.handle();
    info.stage.pName = desc_.entry_point.c_str();
    info.stage.pSpecializationInfo = desc_.spec.info();
    info.layout = layout;
    VkPipeline pipeline = VK_NULL_HANDLE;
    check(vkCreateComputePipelines(device_, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline), "vkCreateComputePipelines");
    pipeline_ = make_device_handle<VkPipeline, vkDestroyPipeline>(device_, pipeline);
}

VkDescriptorSet ComputePipeline::allocate_set(const std::vector<BufferRange>& storage,
                                              const std::vector<BufferRange>& uniform) {
    if (!pool_) {
        throw Error("ComputePipeline::allocate_set: pipeline has no buffer bindings");
    }
    if (sets_allocated_ >= desc_.max_sets) {
        // Checked here because pool exhaustion is otherwise VK_ERROR_OUT_OF_POOL_MEMORY or, pre-1.1, undefined.
        throw Error("ComputePipeline::allocate_set: all " + std::to_string(desc_.max_sets) +
                    " descriptor sets in use (raise ComputePipelineDesc::max_sets)");
    }
    VkDescriptorSetLayout set_layout = set_layout_.get();
    VkDescriptorSetAllocateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
    info.descriptorPool = pool_.get();
    info.descriptorSetCount = 1;
    info.pSetLayouts = &set_layout;
    VkDescriptorSet set = VK_NULL_HANDLE;
    check(vkAllocateDescriptorSets(device_, &info, &set), "vkAllocateDescriptorSets");
    ++sets_allocated_;
    update_set(set, storage, uniform);
    return set;
}

void ComputePipeline::update_set(VkDescriptorSet set, const std::vector<BufferRange>& storage,
                                 const std::vector<BufferRange>& uniform) const {
    if (storage.size() != desc_.storage_buffers || uniform.size() != desc_.uniform_buffers) {
        throw Error("ComputePipeline: got " + std::to_string(storage.size()) + " storage + " +
                    std::to_string(uniform.size()) + " uniform buffers, layout has " +
                    std::to_string(desc_.storage_buffers) + " + " + std::to_string(desc_.uniform_buffers));
    }
    std::vector<VkDescriptorBufferInfo> infos;
    infos.reserve(storage.size() + uniform.size());
    for (const auto& r : storage) infos.push_back({r.buffer, r.offset, r.range});
    for (const auto& r : uniform) infos.push_back({r.buffer, r.offset, r.range});
    std::vector<VkWriteDescriptorSet> writes;
    for (uint32_t i = 0; i < infos.size(); ++i) {
        VkWriteDescriptorSet w{};
        w.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
        w.dstSet = set;
        w.dstBinding = i;
        w.descriptorCount = 1;
        w.descriptorType =
            i < desc_.storage_buffers ? VK_DESCRIPTOR_TYPE_STORAGE_BUFFER : VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        w.pBufferInfo = &infos[i];
        writes.push_back(w);
    }
    vkUpdateDescriptorSets(device_, static_cast<uint32_t>(writes.size()), writes.data(), 0, nullptr);
}

void ComputePipeline::bind(VkCommandBuffer cb, VkDescriptorSet set) const {
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, handle());
    if (set != VK_NULL_HANDLE) {
        vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, layout(), 0, 1, &set, 0, nullptr);
    }
}

void ComputePipeline::push_constants(VkCommandBuffer cb, const void* data, uint32_t bytes, uint32_t offset) const {
    if (offset + bytes > desc_.push_constant_size) {
        throw Error("ComputePipeline::push_constants: " + std::to_string(bytes) + " bytes at offset " +
                    std::to_string(offset) + " exceed the declared range of " +
                    std::to_string(desc_.push_constant_size));
    }
    vkCmdPushConstants(cb, layout(), VK_SHADER_STAGE_COMPUTE_BIT, offset, bytes, data);
}

void ComputePipeline::dispatch_1d(VkCommandBuffer cb, uint32_t elements, uint32_t local_size) {
    if (local_size == 0) {
        throw Error("ComputePipeline::dispatch_1d: local_size must be > 0");
    }
    vkCmdDispatch(cb, (elements + local_size - 1) / local_size, 1, 1);
}

}  // namespace fcomb::vk
