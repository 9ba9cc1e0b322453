#include "render/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>

#include <fmt/format.h>

#include "fcomb/vk/commands.hpp"
#include "gpu/embedded_spirv.hpp"

namespace fcomb::render {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

vk::PipelineLayoutDesc layout_desc(uint32_t texture_sets = 0) {
  vk::PipelineLayoutDesc d;
  d.bindings = {
      {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT},  // Frame
      {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT},                               // Materials
      {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT},                                 // Draws
  };
  d.push_constant_size = sizeof(gpu_layout::PushConstants);
  d.push_constant_stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  d.max_sets = 1;
  if (texture_sets > 0) {
    d.image_bindings = gpu_layout::kTextureSlots;
    d.max_image_sets = texture_sets;
  }
  return d;
}

// One texture set per material (a featured draw of an untextured material binds the all-white set of its material).
uint32_t texture_set_count(const Scene& scene) {
  return static_cast<uint32_t>(std::max<std::size_t>(scene.materials.size(), 1));
}

void put_matrix(float (&dst)[16], const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) dst[c * 4 + r] = static_cast<float>(m[c][r]);
  }
}

}  // namespace

Renderer::Renderer(const vk::Device& device, const Scene& scene, uint32_t width, uint32_t height,
                   VkSampleCountFlagBits samples, VkFormat color_format)
    : device_(device),
      scene_(scene),
      targets_(device, width, height, samples, color_format),
      gpu_scene_(device, scene),
      frame_(vk::Buffer::host_visible(device, sizeof(gpu_layout::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT)),
      materials_(vk::Buffer::host_visible(
          device, std::max<std::size_t>(scene.materials.size(), 1) * sizeof(gpu_layout::Material),
          VK_BUFFER_USAGE_STORAGE_BUFFER_BIT)),
      textures_(device, scene),
      layout_(device, layout_desc()),
      textured_layout_(device, layout_desc(texture_set_count(scene))),
      vertex_(device, gpu::embedded_spirv("mesh.vert.spv")),
      fragment_(device, gpu::embedded_spirv("shade.frag.spv")),
      textured_vertex_(device, gpu::embedded_spirv("mesh_textured.vert.spv")),
      textured_fragment_(device, gpu::embedded_spirv("shade_textured.frag.spv")) {
  set_ = layout_.allocate_set({frame_, materials_, gpu_scene_.draws()});
  textured_set_ = textured_layout_.allocate_set({frame_, materials_, gpu_scene_.draws()});
  if (device.timestamp_valid_bits() > 0) timestamps_.emplace(device, 3);
}

Renderer::~Renderer() = default;

const vk::GraphicsPipeline& Renderer::pipeline(const DrawVariant& v) {
  auto it = pipelines_.find(v.key());
  if (it != pipelines_.end()) return *it->second.second;
  const auto start = Clock::now();
  const bool featured = v.features != 0;
  vk::GraphicsPipelineDesc d;
  d.vertex_bindings = {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  d.vertex_attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
                         {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)}};
  if (featured) {
    d.vertex_attributes.push_back({2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv0)});
    d.vertex_attributes.push_back({3, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv1)});
    d.vertex_attributes.push_back({4, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(Vertex, color)});
    d.vertex_attributes.push_back({5, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(Vertex, tangent)});
  }
  // glTF front faces are counter-clockwise; perspective_vulkan's y flip keeps them counter-clockwise in Vulkan's
  // framebuffer convention. A mirroring transform flips the winding (glTF 2.0 specification, section "Meshes": a
  // negative determinant makes front faces clockwise), so its outside faces reach the rasterizer as "back" faces:
  // that variant culls the "front" ones instead. The front-face convention itself stays, so gl_FrontFacing and
  // `facing` in the shaders mean what they mean for every draw. Double-sided materials draw both sides; the shaders
  // flip back-face normals.
  d.cull_mode = v.culling == Culling::none   ? VK_CULL_MODE_NONE
                : v.culling == Culling::back ? VK_CULL_MODE_BACK_BIT
                                             : VK_CULL_MODE_FRONT_BIT;
  d.front_face = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  d.spec.add(0, static_cast<int32_t>(v.model.glsl_id));           // FCOMB_MODEL
  if (featured) d.spec.add(1, static_cast<int32_t>(v.features));  // FCOMB_FEATURES
  d.spec.add(2, static_cast<int32_t>(v.shading));                 // FCOMB_SHADING
  auto p = featured ? std::make_unique<vk::GraphicsPipeline>(device_, textured_layout_, targets_.pass(),
                                                             textured_vertex_, textured_fragment_, d)
                    : std::make_unique<vk::GraphicsPipeline>(device_, layout_, targets_.pass(), vertex_, fragment_, d);
  pending_pipeline_ms_ += ms_since(start);
  auto& slot = pipelines_[v.key()];
  slot = {v, std::move(p)};
  return *slot.second;
}

VkDescriptorSet Renderer::texture_set(uint32_t material) {
  auto it = texture_sets_.find(material);
  if (it != texture_sets_.end()) return it->second;
  const auto& images = textures_.material_images(material);
  const VkDescriptorSet set = textured_layout_.allocate_image_set({images.begin(), images.end()});
  texture_sets_[material] = set;
  return set;
}

std::vector<ShadingModel> Renderer::built_pipelines() const {
  std::vector<ShadingModel> out;
  for (const auto& [key, entry] : pipelines_) {
    if (std::find(out.begin(), out.end(), entry.first.model) == out.end()) out.push_back(entry.first.model);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<DrawVariant> Renderer::built_variants() const {
  std::vector<DrawVariant> out;
  for (const auto& [key, entry] : pipelines_) out.push_back(entry.first);
  return out;
}

RenderOutput Renderer::render(const FrameSettings& frame, const ShadingPlan& plan) {
  pending_pipeline_ms_ = 0.0;
  std::vector<const vk::GraphicsPipeline*> pipelines;
  std::vector<VkDescriptorSet> texture_sets(scene_.instances.size(), VK_NULL_HANDLE);
  for (const DrawVariant& v : plan.variants) pipelines.push_back(&pipeline(v));
  for (std::size_t i = 0; i < scene_.instances.size(); ++i) {
    if (plan.variants[plan.instance_variant[i]].features != 0)
      texture_sets[i] = texture_set(scene_.instances[i].material);
  }

  gpu_layout::FrameUniforms u{};
  put_matrix(u.view_proj, frame.view.view_projection());
  u.eye[0] = static_cast<float>(frame.view.eye.x);
  u.eye[1] = static_cast<float>(frame.view.eye.y);
  u.eye[2] = static_cast<float>(frame.view.eye.z);
  u.ambient[0] = frame.ambient.r;
  u.ambient[1] = frame.ambient.g;
  u.ambient[2] = frame.ambient.b;
  u.counts[0] = static_cast<uint32_t>(std::min<std::size_t>(frame.lights.size(), gpu_layout::kMaxLights));
  for (uint32_t i = 0; i < u.counts[0]; ++i) u.lights[i] = frame.lights[i];
  frame_.write_bytes(&u, sizeof(u));
  materials_.write(plan.gpu);

  const auto start = Clock::now();
  const VkExtent2D extent = targets_.extent();
  device_.submit_and_wait([&](VkCommandBuffer cb) {
    if (timestamps_) {
      timestamps_->reset(cb);
      timestamps_->write(cb, 0, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT);
    }
    targets_.pass().begin(cb, targets_.framebuffer().handle(), extent, frame.background);
    const VkBuffer vb = gpu_scene_.vertices().handle();
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cb, 0, 1, &vb, &offset);
    vkCmdBindIndexBuffer(cb, gpu_scene_.indices().handle(), 0, VK_INDEX_TYPE_UINT32);
    // Grouped by pipeline: one bind per variant, then every instance that uses it.
    for (std::size_t p = 0; p < plan.variants.size(); ++p) {
      const bool featured = plan.variants[p].features != 0;
      const vk::PipelineLayout& layout = featured ? textured_layout_ : layout_;
      pipelines[p]->bind(cb);
      layout.bind_set(cb, featured ? textured_set_ : set_);
      vk::GraphicsPipeline::set_viewport(cb, extent);
      VkDescriptorSet bound = VK_NULL_HANDLE;
      for (std::size_t i = 0; i < scene_.instances.size(); ++i) {
        if (plan.instance_variant[i] != p) continue;
        const DrawInstance& inst = scene_.instances[i];
        if (featured && texture_sets[i] != bound) {
          layout.bind_image_set(cb, texture_sets[i]);
          bound = texture_sets[i];
        }
        gpu_layout::PushConstants pc;
        pc.draw = static_cast<uint32_t>(i);
        pc.material = inst.material;
        pc.facing = gpu_scene_.facing()[i];
        layout.push(cb, pc);
        const PrimitiveRange& r = gpu_scene_.ranges()[inst.primitive];
        vkCmdDrawIndexed(cb, r.index_count, 1, r.first_index, r.vertex_offset, 0);
      }
    }
    vk::RenderPass::end(cb);
    if (timestamps_) timestamps_->write(cb, 1, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
    targets_.record_readback(cb);
    if (timestamps_) timestamps_->write(cb, 2, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
  });
  RenderOutput out;
  const auto read_start = Clock::now();
  out.image = targets_.read_result();
  out.timings.read_ms = ms_since(read_start);
  out.timings.submit_ms = ms_since(start);
  out.timings.pipelines_ms = pending_pipeline_ms_;
  if (timestamps_) {
    const auto ticks = timestamps_->read_ticks();
    out.timings.gpu_ms = timestamps_->elapsed_ns(ticks, 0, 1) * 1e-6;
    out.timings.readback_gpu_ms = timestamps_->elapsed_ns(ticks, 1, 2) * 1e-6;
  }
  return out;
}

}  // namespace fcomb::render
