// `fcomb isa`: every benchmark throughput kernel and the renderer's fragment pipelines, compiled on the device and
// nothing else (no memory, no submission; isa/compile_only.hpp). On RADV's null hardware (RADV_FORCE_FAMILY) with
// RADV_DEBUG=shaders the driver prints each pipeline's ACO disassembly to stderr between this command's
// "fcomb-isa: begin ID" and "fcomb-isa: end ID" lines; tools/radv_isa.py runs it per GPU family and counts.
#include <cstdio>
#include <memory>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "bench/kernels.hpp"
#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/vulkan_session.hpp"
#include "fcomb/vk/physical_device.hpp"
#include "io/output_files.hpp"
#include "isa/compile_only.hpp"
#include "models/domain.hpp"

namespace fcomb::cli {
namespace {

struct IsaCliOptions {
  std::string device;
  std::string json_path;
  std::vector<std::string> kernels;
  uint32_t iterations = 64;
  bool no_kernels = false;
  bool no_fragments = false;
  bool no_fp16 = false;
  bool validation = false;
};

// RADV on null hardware (RADV_FORCE_FAMILY): it names its device so ("Null hardware (RADV NAVI21)").
bool is_radv_null_hardware(const vk::PhysicalDeviceInfo& d) {
  return d.has_driver_properties && d.driver_id == VK_DRIVER_ID_MESA_RADV && d.name.rfind("Null hardware", 0) == 0;
}

// Mesa 22.3's RADV null winsys cannot tear its device down: vkDestroyDevice calls through a null function pointer
// (SIGSEGV once every pipeline was built, on success and on error alike). The process ends right after, so on null
// hardware the device and instance are left to the operating system; on every other driver they are destroyed as
// usual. Declared after the session, so it runs before the session's destructor.
struct NullHardwareGuard {
  explicit NullHardwareGuard(VulkanSession& s) : session(s) {}
  NullHardwareGuard(const NullHardwareGuard&) = delete;
  NullHardwareGuard& operator=(const NullHardwareGuard&) = delete;
  ~NullHardwareGuard() {
    if (session.device && is_radv_null_hardware(session.device->info())) {
      std::fflush(stdout);
      (void)session.device.release();
      (void)session.instance.release();
    }
  }
  VulkanSession& session;
};

int run(const IsaCliOptions& o) {
  if (o.iterations < 4 || o.iterations > 1024 || o.iterations % 4 != 0) {
    throw DomainError("--iterations must be a multiple of 4 in [4, 1024] (the kernel runs four chains)");
  }
  for (const std::string& k : o.kernels) {
    if (!bench::find_kernel(k)) throw DomainError("--kernel: no benchmark kernel named '" + k + "'");
  }
  isa::CompileOptions options;
  options.kernels = o.kernels;
  options.iterations = o.iterations;
  options.with_kernels = !o.no_kernels;
  options.with_fragments = !o.no_fragments;
  options.with_fp16 = !o.no_fp16;
  const std::vector<isa::PipelineEntry> entries = isa::plan(options);
  // The --json is staged now: an unwritable one fails before the work, not after it (io::StagedOutputs).
  io::StagedOutputs outputs;
  if (!o.json_path.empty()) outputs.stage(o.json_path);

  VulkanSession session = open_session(o.device, o.validation);
  const NullHardwareGuard guard{session};
  const vk::Device& device = *session.device;
  std::printf("device: %s\n", vk::describe(device.info()).c_str());
  std::fflush(stdout);

  // The markers go to stderr, unbuffered like the driver's dump, so each pipeline's disassembly lies between its two.
  isa::Observer observer;
  observer.begin = [](const isa::PipelineEntry& e) { std::fprintf(stderr, "fcomb-isa: begin %s\n", e.id().c_str()); };
  observer.end = [](const isa::PipelineEntry& e) { std::fprintf(stderr, "fcomb-isa: end %s\n", e.id().c_str()); };
  const std::vector<isa::Compiled> compiled = isa::compile(device, entries, options, observer);

  std::size_t built = 0;
  nlohmann::json pipelines = nlohmann::json::array();
  for (const isa::Compiled& c : compiled) {
    if (c.skipped) {
      std::printf("skipped %s: %s\n", c.entry.id().c_str(), c.skipped->c_str());
    } else {
      ++built;
    }
    nlohmann::json j = {{"id", c.entry.id()},
                        {"kind", c.entry.kind == isa::PipelineKind::kernel ? "kernel" : "fragment"},
                        {"name", c.entry.name},
                        {"model_id", c.entry.model_id},
                        {"label", c.entry.label},
                        {"same_function_as", c.entry.same_function_as},
                        {"probe", c.entry.probe},
                        {"brdf", c.entry.brdf},
                        {"block_in_shader", c.entry.block_in_shader},
                        {"fp16", c.entry.fp16},
                        {"spirv", c.entry.spirv},
                        {"compile_ms", c.ms}};
    if (c.entry.shading >= 0) j["shading"] = c.entry.shading == isa::kShadingGltf ? "gltf" : "paper";
    if (c.skipped) j["skipped"] = *c.skipped;
    pipelines.push_back(std::move(j));
  }
  std::printf("compiled %zu of %zu pipelines (ITERATIONS = %u); no device memory allocated, nothing submitted\n", built,
              compiled.size(), o.iterations);
  const std::size_t messages = session.validation_messages();
  if (o.validation) std::printf("validation messages: %zu\n", messages);
  if (!o.json_path.empty()) {
    const nlohmann::json j = {{"device", device.info().name},    {"driver_info", device.info().driver_info},
                              {"iterations", o.iterations},      {"validation", o.validation},
                              {"validation_messages", messages}, {"pipelines", pipelines}};
    outputs.write(o.json_path, j.dump(2) + "\n");
  }
  outputs.commit();
  return messages == 0 ? kExitOk : kExitCheckFailed;
}

}  // namespace

Command add_isa_command(CLI::App& app) {
  auto o = std::make_shared<IsaCliOptions>();
  CLI::App* sub = app.add_subcommand(
      "isa", "compile every benchmark kernel and renderer fragment pipeline on the device, allocating no memory");
  sub->add_option("--device", o->device, "device selector (fcomb devices)");
  sub->add_option("--kernel", o->kernels, "benchmark kernel to compile (repeatable; default every one)");
  sub->add_option("--iterations", o->iterations, "evaluations per invocation, as the benchmark's ITERATIONS")
      ->capture_default_str();
  sub->add_flag("--no-kernels", o->no_kernels, "leave out the benchmark kernels");
  sub->add_flag("--no-fragments", o->no_fragments, "leave out the renderer's fragment pipelines");
  sub->add_flag("--no-fp16", o->no_fp16, "leave out the float16 kernels");
  sub->add_flag("--validation", o->validation, "enable the Khronos validation layer (exit 1 on any message)");
  sub->add_option("--json", o->json_path, "also write the list of pipelines built as JSON");
  return [o] { return run(*o); };
}

}  // namespace fcomb::cli
