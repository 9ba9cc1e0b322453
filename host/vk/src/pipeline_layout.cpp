#include "fcomb/vk/pipeline_layout.hpp"

#include "fcomb/vk/error.hpp"

#include <string>

namespace fcomb::vk {

PipelineLayout::PipelineLayout(const Device& device, const PipelineLayoutDesc& desc)
    : device_(device.handle()), desc_(desc) {
  if (desc.push_constant_size % 4 != 0) {
    throw Error("PipelineLayout: push_constant_size must be a multiple of 4");
  }
  if (desc.push_constant_size > device.limits().maxPushConstantsSize) {
    throw Error("PipelineLayout: push_constant_size " + std::to_string(desc.push_constant_size) +
                " exceeds maxPushConstantsSize " + std::to_string(device.limits().maxPushConstantsSize));
  }
  std::vector<VkDescriptorSetLayoutBinding> bindings;
  uint32_t uniform_count = 0;
  uint32_t storage_count = 0;
  for (uint32_t i = 0; i < desc.bindings.size(); ++i) {
    const DescriptorBinding& d = desc.bindings[i];
    if (d.type == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER) {
      ++uniform_count;
    } else if (d.type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER) {
      ++storage_count;
    } else {
      throw Error("PipelineLayout: only uniform and storage buffer bindings are supported");
    }
    VkDescriptorSetLayoutBinding b{};
    b.binding = i;
    b.descriptorType = d.type;
    b.descriptorCount = 1;
    b.stageFlags = d.stages;
    bindings.push_back(b);
  }
  VkDescriptorSetLayoutCreateInfo set_info{};
  set_info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
  set_info.bindingCount = static_cast<uint32_t>(bindings.size());
  set_info.pBindings = bindings.data();
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  check(vkCreateDescriptorSetLayout(device_, &set_info, nullptr, &set_layout), "vkCreateDescriptorSetLayout");
  set_layout_ = make_device_handle<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>(device_, set_layout);

  std::vector<VkDescriptorSetLayout> set_layouts{set_layout};
  if (desc.image_bindings > 0) {
    std::vector<VkDescriptorSetLayoutBinding> image_bindings;
    for (uint32_t i = 0; i < desc.image_bindings; ++i) {
      VkDescriptorSetLayoutBinding b{};
      b.binding = i;
      b.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
      b.descriptorCount = 1;
      b.stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT;
      image_bindings.push_back(b);
    }
    VkDescriptorSetLayoutCreateInfo image_info{};
    image_info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
    image_info.bindingCount = desc.image_bindings;
    image_info.pBindings = image_bindings.data();
    VkDescriptorSetLayout image_layout = VK_NULL_HANDLE;
    check(vkCreateDescriptorSetLayout(device_, &image_info, nullptr, &image_layout), "vkCreateDescriptorSetLayout");
    image_set_layout_ = make_device_handle<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>(device_, image_layout);
    set_layouts.push_back(image_layout);
    if (desc.max_image_sets > 0) {
      const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                      desc.image_bindings * desc.max_image_sets};
      VkDescriptorPoolCreateInfo pool_info{};
      pool_info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
      pool_info.maxSets = desc.max_image_sets;
      pool_info.poolSizeCount = 1;
      pool_info.pPoolSizes = &size;
      VkDescriptorPool pool = VK_NULL_HANDLE;
      check(vkCreateDescriptorPool(device_, &pool_info, nullptr, &pool), "vkCreateDescriptorPool");
      image_pool_ = make_device_handle<VkDescriptorPool, vkDestroyDescriptorPool>(device_, pool);
    }
  }

  VkPushConstantRange push{};
  push.stageFlags = desc.push_constant_stages;
  push.size = desc.push_constant_size;
  VkPipelineLayoutCreateInfo layout_info{};
  layout_info.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
  layout_info.setLayoutCount = static_cast<uint32_t>(set_layouts.size());
  layout_info.pSetLayouts = set_layouts.data();
  layout_info.pushConstantRangeCount = desc.push_constant_size > 0 ? 1 : 0;
  layout_info.pPushConstantRanges = &push;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  check(vkCreatePipelineLayout(device_, &layout_info, nullptr, &layout), "vkCreatePipelineLayout");
  layout_ = make_device_handle<VkPipelineLayout, vkDestroyPipelineLayout>(device_, layout);

  std::vector<VkDescriptorPoolSize> sizes;  // zero-count sizes are invalid
  if (uniform_count > 0) sizes.push_back({VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uniform_count * desc.max_sets});
  if (storage_count > 0) sizes.push_back({VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, storage_count * desc.max_sets});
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
}

namespace {

// One set of `layout` from `pool`: the buffer sets and the image sets are allocated alike.
VkDescriptorSet allocate_one_set(VkDevice device, VkDescriptorPool pool, VkDescriptorSetLayout layout) {
  VkDescriptorSetAllocateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
  info.descriptorPool = pool;
  info.descriptorSetCount = 1;
  info.pSetLayouts = &layout;
  VkDescriptorSet set = VK_NULL_HANDLE;
  check(vkAllocateDescriptorSets(device, &info, &set), "vkAllocateDescriptorSets");
  return set;
}

}  // namespace

VkDescriptorSet PipelineLayout::allocate_set(const std::vector<BufferRange>& buffers) {
  if (!pool_) throw Error("PipelineLayout::allocate_set: layout has no buffer bindings");
  if (sets_allocated_ >= desc_.max_sets) {
    throw Error("PipelineLayout::allocate_set: all " + std::to_string(desc_.max_sets) +
                " descriptor sets in use (raise PipelineLayoutDesc::max_sets)");
  }
  VkDescriptorSet set = allocate_one_set(device_, pool_.get(), set_layout_.get());
  ++sets_allocated_;
  update_set(set, buffers);
  return set;
}

void PipelineLayout::update_set(VkDescriptorSet set, const std::vector<BufferRange>& buffers) const {
  if (buffers.size() != desc_.bindings.size()) {
    throw Error("PipelineLayout: got " + std::to_string(buffers.size()) + " buffers for " +
                std::to_string(desc_.bindings.size()) + " bindings");
  }
  std::vector<VkDescriptorBufferInfo> infos;
  infos.reserve(buffers.size());
  for (const auto& r : buffers) infos.push_back({r.buffer, r.offset, r.range});
  std::vector<VkWriteDescriptorSet> writes;
  for (uint32_t i = 0; i < infos.size(); ++i) {
    VkWriteDescriptorSet w{};
    w.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
    w.dstSet = set;
    w.dstBinding = i;
    w.descriptorCount = 1;
    w.descriptorType = desc_.bindings[i].type;
    w.pBufferInfo = &infos[i];
    writes.push_back(w);
  }
  vkUpdateDescriptorSets(device_, static_cast<uint32_t>(writes.size()), writes.data(), 0, nullptr);
}

void PipelineLayout::bind_set(VkCommandBuffer cb, VkDescriptorSet set, VkPipelineBindPoint bind_point) const {
  vkCmdBindDescriptorSets(cb, bind_point, handle(), 0, 1, &set, 0, nullptr);
}

VkDescriptorSet PipelineLayout::allocate_image_set(const std::vector<SampledImage>& images) {
  if (!image_pool_) throw Error("PipelineLayout::allocate_image_set: layout has no image set");
  if (image_sets_allocated_ >= desc_.max_image_sets) {
    throw Error("PipelineLayout::allocate_image_set: all " + std::to_string(desc_.max_image_sets) +
                " image sets in use (raise PipelineLayoutDesc::max_image_sets)");
  }
  if (images.size() != desc_.image_bindings) {
    throw Error("PipelineLayout: got " + std::to_string(images.size()) + " images for " +
                std::to_string(desc_.image_bindings) + " image bindings");
  }
  VkDescriptorSet set = allocate_one_set(device_, image_pool_.get(), image_set_layout_.get());
  ++image_sets_allocated_;
  std::vector<VkDescriptorImageInfo> infos;
  infos.reserve(images.size());
  for (const SampledImage& i : images) infos.push_back({i.sampler, i.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
  std::vector<VkWriteDescriptorSet> writes;
  for (uint32_t i = 0; i < infos.size(); ++i) {
    VkWriteDescriptorSet w{};
    w.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
    w.dstSet = set;
    w.dstBinding = i;
    w.descriptorCount = 1;
    w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    w.pImageInfo = &infos[i];
    writes.push_back(w);
  }
  vkUpdateDescriptorSets(device_, static_cast<uint32_t>(writes.size()), writes.data(), 0, nullptr);
  return set;
}

void PipelineLayout::bind_image_set(VkCommandBuffer cb, VkDescriptorSet set) const {
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, handle(), 1, 1, &set, 0, nullptr);
}

void PipelineLayout::push_constants(VkCommandBuffer cb, const void* data, uint32_t bytes, uint32_t offset) const {
  if (offset + bytes > desc_.push_constant_size) {
    throw Error("PipelineLayout::push_constants: " + std::to_string(bytes) + " bytes at offset " +
                std::to_string(offset) + " exceed the declared range of " + std::to_string(desc_.push_constant_size));
  }
  vkCmdPushConstants(cb, handle(), desc_.push_constant_stages, offset, bytes, data);
}

}  // namespace fcomb::vk
