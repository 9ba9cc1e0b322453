#include "isa/compile_only.hpp"

#include <array>
#include <chrono>
#include <memory>
#include <stdexcept>

#include "bench/bench_spirv.hpp"
#include "bench/kernels.hpp"
#include "fcomb/vk/graphics_pipeline.hpp"
#include "fcomb/vk/image.hpp"
#include "fcomb/vk/pipeline.hpp"
#include "fcomb/vk/pipeline_layout.hpp"
#include "fcomb/vk/render_pass.hpp"
#include "fcomb/vk/shader.hpp"
#include "gpu/embedded_spirv.hpp"
#include "gpu/gpu_layout.hpp"
#include "models/catalogue.hpp"

namespace fcomb::isa {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// The throughput kernel's SPIR-V, chosen as bench/throughput.cpp chooses it for the one-lobe run (lights = 0).
std::string kernel_spirv(const bench::Kernel& k) {
  return k.pieces ? "throughput_pieces.comp.spv" : k.fp16 ? "throughput_f16.comp.spv" : "throughput.comp.spv";
}

// The renderer's fragment rows: every catalogue row the renderer takes (kRender), lobes, fits in the shader and the
// BRDFs alike, in catalogue order.
std::vector<const CatalogueEntry*> render_rows() {
  std::vector<const CatalogueEntry*> rows;
  for (const CatalogueEntry& e : kCatalogue) {
    if (e.has(kRender)) rows.push_back(&e);
  }
  return rows;
}

// The gltf mode refuses phong (a lobe of R.V, not a distribution of N.H) and the whole BRDFs
// (shading/shading_plan.cpp, make_shading_plan); the no-specular baseline is taken in both modes.
bool gltf_accepts(const CatalogueEntry& e) { return !e.is_brdf() && e.model != Model::phong; }

// The renderer's set-0 layout for draws without features (render/renderer.cpp, layout_desc(0)): frame UBO, materials
// and draws SSBOs, the push-constant block. max_sets 0: no descriptor pool, since nothing is bound.
vk::PipelineLayoutDesc render_layout_desc() {
  vk::PipelineLayoutDesc d;
  d.bindings = {
      {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT},  // Frame
      {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT},                               // Materials
      {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT},                                 // Draws
  };
  d.push_constant_size = sizeof(render::gpu_layout::PushConstants);
  d.push_constant_stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  d.max_sets = 0;
  return d;
}

// The render pass the renderer's targets make (render/render_targets.cpp, choose_formats and choose_samples with no
// --samples): the first renderable float colour format, the first depth format, 4x MSAA where both attachments take
// it. Only a render pass: no image behind it. The colour format decides the fragment shader's export instruction.
vk::RenderPassDesc render_pass_desc(const vk::Device& device) {
  vk::RenderPassDesc d;
  for (VkFormat c : {VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_R16G16B16A16_SFLOAT}) {
    if (vk::supports_optimal_features(device, c,
                                      VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT)) {
      d.color_format = c;
      break;
    }
  }
  const std::array<VkFormat, 3> depths{VK_FORMAT_D32_SFLOAT, VK_FORMAT_D24_UNORM_S8_UINT, VK_FORMAT_D16_UNORM};
  d.depth_format = vk::first_supported_format(device, depths, VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT)
                       .value_or(VK_FORMAT_UNDEFINED);
  if (d.color_format == VK_FORMAT_UNDEFINED) d.color_format = VK_FORMAT_R32G32B32A32_SFLOAT;  // the pass says no
  const VkSampleCountFlags both =
      device.limits().framebufferColorSampleCounts & device.limits().framebufferDepthSampleCounts;
  d.samples = (both & VK_SAMPLE_COUNT_4_BIT) != 0 ? VK_SAMPLE_COUNT_4_BIT : VK_SAMPLE_COUNT_1_BIT;
  d.color_final_layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  return d;
}

// Renderer::pipeline's state for a draw without features. The vertex input is render::Vertex's (72-byte stride,
// position at 0, normal at 12; render/gpu_scene.hpp): it shapes only the vertex stage, which is not counted.
vk::GraphicsPipelineDesc fragment_pipeline_desc(const PipelineEntry& e) {
  vk::GraphicsPipelineDesc d;
  d.vertex_bindings = {{0, 72, VK_VERTEX_INPUT_RATE_VERTEX}};
  d.vertex_attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}, {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 12}};
  d.cull_mode = VK_CULL_MODE_BACK_BIT;
  d.front_face = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  d.spec.add(0, static_cast<int32_t>(e.model_id));  // FCOMB_MODEL
  d.spec.add(2, static_cast<int32_t>(e.shading));   // FCOMB_SHADING
  return d;
}

// What the fragment pipelines share: made once, on first need.
struct RenderState {
  explicit RenderState(const vk::Device& device)
      : pass(device, render_pass_desc(device)),
        layout(device, render_layout_desc()),
        vertex(device, gpu::embedded_spirv("mesh.vert.spv")),
        fragment(device, gpu::embedded_spirv("shade.frag.spv")) {}
  vk::RenderPass pass;
  vk::PipelineLayout layout;
  vk::ShaderModule vertex;
  vk::ShaderModule fragment;
};

}  // namespace

std::string PipelineEntry::id() const {
  if (kind == PipelineKind::kernel) return "kernel/" + name;
  return std::string("fragment/") + (shading == kShadingGltf ? "gltf/" : "paper/") + name;
}

std::vector<PipelineEntry> plan(const CompileOptions& o) {
  std::vector<PipelineEntry> out;
  if (o.with_kernels) {
    std::vector<bench::Kernel> kernels;
    if (o.kernels.empty()) {
      kernels = bench::all_kernels(o.with_fp16);
    } else {
      for (const std::string& name : o.kernels) {
        const auto k = bench::find_kernel(name);
        if (!k) throw std::invalid_argument("isa: no benchmark kernel named '" + name + "'");
        kernels.push_back(*k);
      }
    }
    for (const bench::Kernel& k : kernels) {
      PipelineEntry e;
      e.kind = PipelineKind::kernel;
      e.name = k.name;
      e.model_id = k.model_id;
      e.fp16 = k.fp16;
      e.spirv = kernel_spirv(k);
      e.label = k.label;
      e.same_function_as = k.same_function_as;
      e.probe = k.probe;
      e.brdf = k.brdf;
      e.block_in_shader = k.block_in_shader;
      out.push_back(std::move(e));
    }
  }
  if (o.with_fragments) {
    for (int shading : {kShadingPaper, kShadingGltf}) {
      PipelineEntry empty;
      empty.kind = PipelineKind::fragment;
      empty.name = "empty";
      empty.model_id = bench::kEmptyKernelId;
      empty.shading = shading;
      empty.spirv = "shade.frag.spv";
      empty.label = "no specular";
      out.push_back(empty);
      for (const CatalogueEntry* row : render_rows()) {
        if (shading == kShadingGltf && !gltf_accepts(*row)) continue;
        PipelineEntry e = empty;
        e.name = std::string(row->name);
        e.model_id = row->glsl_id;
        e.label = std::string(row->label);
        e.brdf = row->is_brdf();
        e.block_in_shader = row->evaluator == Evaluator::lobe_fit_in_shader;
        out.push_back(std::move(e));
      }
    }
  }
  return out;
}

std::vector<Compiled> compile(const vk::Device& device, const std::vector<PipelineEntry>& entries,
                              const CompileOptions& o, const Observer& observer) {
  std::vector<Compiled> out;
  std::unique_ptr<RenderState> render;
  for (const PipelineEntry& e : entries) {
    Compiled c;
    c.entry = e;
    if (e.fp16 && !device.enabled_features().shader_float16) {
      c.skipped = "the device has no shaderFloat16 (or it was not enabled)";
      out.push_back(std::move(c));
      continue;
    }
    if (e.kind == PipelineKind::kernel) {
      // bench/throughput.cpp's pipeline state: three storage buffers (cosines, lobe block, results), 12 bytes of
      // push constants, FCOMB_MODEL / local size / ITERATIONS as specialization constants. No descriptor pool.
      const auto words = gpu::bench_spirv(e.spirv);
      const vk::ShaderModule shader(device, words);
      vk::ComputePipelineDesc desc;
      desc.storage_buffers = 3;
      desc.push_constant_size = 12;
      desc.max_sets = 0;
      desc.spec.add(0, static_cast<int32_t>(e.model_id))
          .add(1, o.local_size)
          .add(2, static_cast<int32_t>(o.iterations));
      if (observer.begin) observer.begin(e);
      const auto start = Clock::now();
      { const vk::ComputePipeline pipeline(device, shader, desc); }
      c.ms = ms_since(start);
    } else {
      if (!render) render = std::make_unique<RenderState>(device);
      const vk::GraphicsPipelineDesc desc = fragment_pipeline_desc(e);
      if (observer.begin) observer.begin(e);
      const auto start = Clock::now();
      {
        const vk::GraphicsPipeline pipeline(device, render->layout, render->pass, render->vertex, render->fragment,
                                            desc);
      }
      c.ms = ms_since(start);
    }
    if (observer.end) observer.end(e);
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace fcomb::isa
