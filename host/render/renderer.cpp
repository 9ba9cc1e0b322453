#include "render/renderer.hpp"

#include <chrono>
#include <cstring>

#include <fmt/format.h>

#include "fcomb/vk/commands.hpp"
#include "gpu/embedded_spirv.hpp"

namespace fcomb::render {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

vk::PipelineLayoutDesc layout_desc() {
  vk::PipelineLayoutDesc d;
  d.bindings = {
      {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT},  // Frame
      {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT},                               // Materials
      {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT},                                 // Draws
  };
  d.push_constant_size = sizeof(gpu_layout::PushConstants);
  d.push_constant_stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  d.max_sets = 1;
  return d;
}

void put_matrix(float (&dst)[16], const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) dst[c * 4 + r] = static_cast<float>(m[c][r]);
  }
}

}  // namespace

Renderer::Renderer(const vk::Device& device, const Scene& scene, uint32_t width, uint32_t height,
                   VkSampleCountFlagBits samples)
    : device_(device),
      scene_(scene),
      targets_(device, width, height, samples),
      gpu_scene_(device, scene),
      frame_(vk::Buffer::host_visible(device, sizeof(gpu_layout::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT)),
      materials_(vk::Buffer::host_visible(
          device, std::max<std::size_t>(scene.materials.size(), 1) * sizeof(gpu_layout::Material),
          VK_BUFFER_USAGE_STORAGE_BUFFER_BIT)),
      layout_(device, layout_desc()),
      vertex_(device, gpu::embedded_spirv("mesh.vert.spv")),
      fragment_(device, gpu::embedded_spirv("shade.frag.spv")) {
  set_ = layout_.allocate_set({frame_, materials_, gpu_scene_.draws()});
  if (device.timestamp_valid_bits() > 0) timestamps_.emplace(device, 2);
}

Renderer::~Renderer() = default;

const vk::GraphicsPipeline& Renderer::pipeline(const ShadingModel& model) {
  auto it = pipelines_.find(model.glsl_id);
  if (it != pipelines_.end()) return *it->second.second;
  const auto start = Clock::now();
  vk::GraphicsPipelineDesc d;
  d.vertex_bindings = {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  d.vertex_attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
                         {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)}};
  d.cull_mode = VK_CULL_MODE_NONE;  // double-sided materials; shade.frag flips back-face normals
  // glTF front faces are counter-clockwise; perspective_vulkan's y flip keeps them counter-clockwise in
  // Vulkan's framebuffer convention.
  d.front_face = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  d.spec.add(0, static_cast<int32_t>(model.glsl_id));  // FCOMB_MODEL
  auto p = std::make_unique<vk::GraphicsPipeline>(device_, layout_, targets_.pass(), vertex_, fragment_, d);
  pending_pipeline_ms_ += ms_since(start);
  auto& slot = pipelines_[model.glsl_id];
  slot = {model, std::move(p)};
  return *slot.second;
}

std::vector<ShadingModel> Renderer::built_pipelines() const {
  std::vector<ShadingModel> out;
  for (const auto& [id, entry] : pipelines_) out.push_back(entry.first);
  return out;
}

RenderOutput Renderer::render(const FrameSettings& frame, const ShadingPlan& plan) {
  pending_pipeline_ms_ = 0.0;
  std::vector<const vk::GraphicsPipeline*> pipelines;
  for (const ShadingModel& m : plan.pipelines) pipelines.push_back(&pipeline(m));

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
    layout_.bind_set(cb, set_);
    // Grouped by pipeline: one bind per model, then every instance whose material uses it.
    for (std::size_t p = 0; p < plan.pipelines.size(); ++p) {
      pipelines[p]->bind(cb);
      vk::GraphicsPipeline::set_viewport(cb, extent);
      for (std::size_t i = 0; i < scene_.instances.size(); ++i) {
        const DrawInstance& inst = scene_.instances[i];
        if (!(plan.sets[plan.material_set[inst.material]].model == plan.pipelines[p])) continue;
        gpu_layout::PushConstants pc;
        pc.draw = static_cast<uint32_t>(i);
        pc.material = inst.material;
        pc.facing = gpu_scene_.facing()[i];
        layout_.push(cb, pc);
        const PrimitiveRange& r = gpu_scene_.ranges()[inst.primitive];
        vkCmdDrawIndexed(cb, r.index_count, 1, r.first_index, r.vertex_offset, 0);
      }
    }
    vk::RenderPass::end(cb);
    if (timestamps_) timestamps_->write(cb, 1, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
    targets_.record_readback(cb);
  });
  RenderOutput out;
  out.image = targets_.read_result();
  out.timings.submit_ms = ms_since(start);
  out.timings.pipelines_ms = pending_pipeline_ms_;
  if (timestamps_) {
    const auto ticks = timestamps_->read_ticks();
    out.timings.gpu_ms = timestamps_->elapsed_ns(ticks, 0, 1) * 1e-6;
  }
  return out;
}

}  // namespace fcomb::render
