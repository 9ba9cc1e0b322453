// Draws a loaded scene offscreen with one graphics pipeline per draw variant the plan lists (specular model =
// FCOMB_MODEL, shader features = FCOMB_FEATURES, culling; shading_plan.hpp) and reads the linear float result back.
// Draws without features use mesh.vert + shade.frag on a layout with no texture set; the others mesh_textured.vert
// + shade_textured.frag with one texture set per textured material. Geometry, textures, targets, layouts and
// descriptor sets are made once; pipelines are built on first use and cached, so `compare` renders every model in
// one session.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "fcomb/vk/buffer.hpp"
#include "fcomb/vk/device.hpp"
#include "fcomb/vk/graphics_pipeline.hpp"
#include "fcomb/vk/queries.hpp"
#include "fcomb/vk/shader.hpp"
#include "shading/camera.hpp"
#include "image/float_image.hpp"
#include "render/gpu_scene.hpp"
#include "render/gpu_textures.hpp"
#include "shading/lighting.hpp"
#include "render/render_targets.hpp"
#include "shading/shading_plan.hpp"

namespace fcomb::render {

struct FrameSettings {
  View view;
  std::vector<gpu_layout::Light> lights;
  glm::vec3 ambient{0.0f};
  // Linear background; alpha 0 so the resolved alpha is the coverage.
  std::array<float, 4> background{0.02f, 0.02f, 0.02f, 0.0f};
};

struct RenderTimings {
  double pipelines_ms = 0.0;      // pipelines built for this render (0 when all were cached)
  double gpu_ms = -1.0;           // render pass on the GPU by timestamp queries; -1 when the queue has none
  double submit_ms = 0.0;         // record + submit + wait + readback, wall clock
  double readback_gpu_ms = -1.0;  // the result image's copy into the host-visible buffer, by timestamps; -1: none
  double read_ms = 0.0;           // the host's read of that buffer into the float image, wall clock
};

struct RenderOutput {
  FloatImage image;
  RenderTimings timings;
};

class Renderer {
 public:
  // `device` and `scene` must outlive the renderer (it keeps references; geometry is uploaded here).
  // color_format: as RenderTargets' (VK_FORMAT_UNDEFINED: the default float target).
  Renderer(const vk::Device& device, const Scene& scene, uint32_t width, uint32_t height, VkSampleCountFlagBits samples,
           VkFormat color_format = VK_FORMAT_UNDEFINED);
  ~Renderer();

  // Renders with the plan's materials; pipelines for the plan's models are built if not cached yet.
  RenderOutput render(const FrameSettings& frame, const ShadingPlan& plan);

  const RenderTargets& targets() const { return targets_; }
  const GpuScene& gpu_scene() const { return gpu_scene_; }
  const GpuTextures& textures() const { return textures_; }
  std::vector<ShadingModel> built_pipelines() const;  // distinct models, ascending GLSL id
  std::vector<DrawVariant> built_variants() const;    // ascending

 private:
  const vk::GraphicsPipeline& pipeline(const DrawVariant& variant);
  VkDescriptorSet texture_set(uint32_t material);

  const vk::Device& device_;
  const Scene& scene_;
  RenderTargets targets_;
  GpuScene gpu_scene_;
  vk::Buffer frame_;
  vk::Buffer materials_;
  GpuTextures textures_;
  vk::PipelineLayout layout_;           // set 0 only: draws without features
  vk::PipelineLayout textured_layout_;  // set 0 + the texture set
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  VkDescriptorSet textured_set_ = VK_NULL_HANDLE;     // the same buffers, allocated from textured_layout_
  std::map<uint32_t, VkDescriptorSet> texture_sets_;  // per material, made on first use
  vk::ShaderModule vertex_;
  vk::ShaderModule fragment_;
  vk::ShaderModule textured_vertex_;
  vk::ShaderModule textured_fragment_;
  std::map<decltype(DrawVariant{}.key()), std::pair<DrawVariant, std::unique_ptr<vk::GraphicsPipeline>>> pipelines_;
  std::optional<vk::TimestampQueries> timestamps_;
  double pending_pipeline_ms_ = 0.0;
};

}  // namespace fcomb::render
