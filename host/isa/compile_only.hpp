// Compile-only: every pipeline the benchmark and the renderer build, created on a device and nothing more. Shader
// modules, descriptor-set and pipeline layouts, a render pass and the pipelines themselves: no VkDeviceMemory, no
// buffer or image, no descriptor pool, no command buffer, no submission. That is what a driver that compiles but
// cannot run accepts: RADV on null hardware (RADV_FORCE_FAMILY=navi21 ...), whose ACO disassembly of each pipeline
// RADV_DEBUG=shaders prints to stderr (tools/radv_isa.py reads it; docs/gpu-isa.md).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fcomb/vk/device.hpp"

namespace fcomb::isa {

enum class PipelineKind {
  kernel,    // a benchmark throughput kernel (host/bench/throughput.cpp's pipeline state)
  fragment,  // the renderer's untextured pipeline, mesh.vert + shade.frag (host/render/renderer.cpp's state)
};

// FCOMB_SHADING (shaders/render/render_layout.glsl): RENDER_SHADING_PAPER, RENDER_SHADING_GLTF.
inline constexpr int kShadingPaper = 0;
inline constexpr int kShadingGltf = 1;

struct PipelineEntry {
  PipelineKind kind = PipelineKind::kernel;
  std::string name;  // the bench kernel's name ("f_comb", "empty", "f_kv_f16"), or the fragment's model name
  int model_id = 0;  // FCOMB_MODEL (constant_id 0)
  int shading = -1;  // fragment: FCOMB_SHADING (constant_id 2); -1 for kernels
  bool fp16 = false;
  std::string spirv;  // the embedded SPIR-V it is made from
  // What the row is, for the tables (bench::Kernel's and the catalogue's words): its label; the row whose function a
  // formulation spells ("" for the library's own rows); a probe (not the row's function); a BRDF of four cosines
  // (not a lobe of c); a block the shader derives from n (hoisted out of the throughput kernel's loop).
  std::string label;
  std::string same_function_as;
  bool probe = false;
  bool brdf = false;
  bool block_in_shader = false;
  // "kernel/f_comb", "fragment/paper/f_comb": what the markers around the pipeline's creation name it.
  std::string id() const;
};

struct CompileOptions {
  std::vector<std::string> kernels;  // bench kernel names to build; empty: every one (bench::all_kernels)
  bool with_kernels = true;
  bool with_fragments = true;
  bool with_fp16 = true;     // the float16 kernels (skipped, and said, where the device has no shaderFloat16)
  uint32_t iterations = 64;  // ITERATIONS (constant_id 2): bench's ThroughputOptions default
  uint32_t local_size = 64;  // local_size_x_id 1: bench's kLocalSize
};

// The pipelines, in the order they are built: the kernels in bench::all_kernels order ("empty" first), then the
// fragment pipelines: paper shading for every renderer row (lobes, fits in the shader, the BRDFs) and for the
// no-specular baseline "empty" (bench::kEmptyKernelId: fcomb_specular returns 0), then gltf shading for the same
// rows less those the gltf mode refuses (phong and the BRDFs; shading/shading_plan.cpp). std::invalid_argument for a
// kernel name the benchmark does not have.
std::vector<PipelineEntry> plan(const CompileOptions& options);

struct Compiled {
  PipelineEntry entry;
  double ms = 0.0;                     // vkCreate*Pipelines wall time
  std::optional<std::string> skipped;  // why it was not built (a feature the device lacks)
};

struct Observer {
  std::function<void(const PipelineEntry&)> begin;  // just before the pipeline is created (may be empty)
  std::function<void(const PipelineEntry&)> end;    // just after it was created and destroyed again
};

// Builds each entry on `device` and destroys it again, so the driver's dump of each pipeline lies between begin and
// end. A float16 kernel on a device without shaderFloat16 enabled is skipped (Compiled::skipped says so). Throws
// vk::Error where the driver refuses one.
std::vector<Compiled> compile(const vk::Device& device, const std::vector<PipelineEntry>& entries,
                              const CompileOptions& options, const Observer& observer = {});

}  // namespace fcomb::isa
