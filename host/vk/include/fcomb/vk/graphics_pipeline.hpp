// Graphics pipelines for offscreen rendering: a descriptor/pipeline layout shared by several pipelines (one per
// specialization of the same shaders), and the pipeline itself with vertex input, depth test and MSAA state.
// Viewport and scissor are dynamic (core 1.0), so one pipeline serves every image size.
#pragma once

#include "fcomb/vk/device.hpp"
#include "fcomb/vk/pipeline.hpp"
#include "fcomb/vk/render_pass.hpp"
#include "fcomb/vk/shader.hpp"

#include <vector>

namespace fcomb::vk {

struct DescriptorBinding {
    VkDescriptorType type = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;  // uniform or storage buffer
    VkShaderStageFlags stages = VK_SHADER_STAGE_ALL_GRAPHICS;
};

struct PipelineLayoutDesc {
    std::vector<DescriptorBinding> bindings;  // binding i = bindings[i], one descriptor each, set 0
    uint32_t push_constant_size = 0;          // bytes, multiple of 4, at most maxPushConstantsSize
    VkShaderStageFlags push_constant_stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    uint32_t max_sets = 1;
};

// Descriptor-set layout + pipeline layout + a pool for its sets. Kept apart from the pipeline (unlike
// ComputePipeline) because pipelines that differ only in specialization constants share one layout and one set.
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
    void push_constants(VkCommandBuffer cb, const void* data, uint32_t bytes, uint32_t offset = 0) const;
    template <typename T>
    void push(VkCommandBuffer cb, const T& data) const {
        push_constants(cb, &data, static_cast<uint32_t>(sizeof(T)));
    }

private:
    VkDevice device_ = VK_NULL_HANDLE;
    PipelineLayoutDesc desc_;
    uint32_t sets_allocated_ = 0;
    DeviceHandle<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout> set_layout_;
    DeviceHandle<VkPipelineLayout, vkDestroyPipelineLayout> layout_;
    DeviceHandle<VkDescriptorPool, vkDestroyDescriptorPool> pool_;
};

struct VertexAttribute {
    uint32_t location = 0;
    uint32_t binding = 0;
    VkFormat format = VK_FORMAT_R32G32B32_SFLOAT;
    uint32_t offset = 0;
};

struct GraphicsPipelineDesc {
    std::vector<VkVertexInputBindingDescription> vertex_bindings;  // per-vertex rate
    std::vector<VertexAttribute> vertex_attributes;
    VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkCullModeFlags cull_mode = VK_CULL_MODE_NONE;
    VkFrontFace front_face = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    bool depth_test = true;  // LESS, with writes; ignored when the render pass has no depth attachment
    // Specialization constants, given to both stages (ids a stage does not declare are ignored).
    SpecConstants spec;
    std::string vertex_entry = "main";
    std::string fragment_entry = "main";
};

// Samples come from the render pass; one colour attachment, blending off, fill mode, line width 1.
class GraphicsPipeline {
public:
    GraphicsPipeline(const Device& device, const PipelineLayout& layout, const RenderPass& pass,
                     const ShaderModule& vertex, const ShaderModule& fragment, const GraphicsPipelineDesc& desc);
    VkPipeline handle() const noexcept { return pipeline_.get(); }
    VkPipelineLayout layout() const noexcept { return layout_; }

    void bind(VkCommandBuffer cb) const { vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, handle()); }
    // Dynamic viewport (depth 0..1) and scissor over the whole extent.
    static void set_viewport(VkCommandBuffer cb, VkExtent2D extent);

private:
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    DeviceHandle<VkPipeline, vkDestroyPipeline> pipeline_;
};

}  // namespace fcomb::vk
