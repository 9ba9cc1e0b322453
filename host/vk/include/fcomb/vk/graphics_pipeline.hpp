// Graphics pipelines for offscreen rendering, on a PipelineLayout shared by several pipelines (one per
// specialization of the same shaders): vertex input, depth test and MSAA state.
// Viewport and scissor are dynamic (core 1.0), so one pipeline serves every image size.
#pragma once

#include "fcomb/vk/device.hpp"
#include "fcomb/vk/pipeline.hpp"
#include "fcomb/vk/pipeline_layout.hpp"
#include "fcomb/vk/render_pass.hpp"
#include "fcomb/vk/shader.hpp"

#include <vector>

namespace fcomb::vk {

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
