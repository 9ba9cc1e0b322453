// `fcomb bench`: every model's cost on the device (compute throughput, op counts, host coefficient cost, scaling).
// The plan and the measurements are bench/plan; this parses the options and prints each section's table.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "bench/bench_report.hpp"
#include "bench/plan.hpp"
#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "io/output_files.hpp"
#include "cli/vulkan_session.hpp"
#include "models/domain.hpp"

namespace fcomb::cli {
namespace {

struct BenchCliOptions {
  std::string device;
  std::string json_path;
  std::vector<std::string> kernels;
  std::string distribution = "both";
  double shininess = 80.0;
  uint32_t invocations = 1u << 18;
  uint32_t repetitions = 15;
  bool quick = false;
  bool no_scaling = false;
  bool validation = false;
  bool no_fragment = false;
  std::string assets = FCOMB_SOURCE_DIR "/assets";
};

std::vector<bench::Distribution> distributions(const std::string& s) {
  if (s == "coherent") return {bench::Distribution::coherent};
  if (s == "divergent") return {bench::Distribution::divergent};
  if (s == "both") return {bench::Distribution::coherent, bench::Distribution::divergent};
  throw DomainError("--distribution must be coherent, divergent or both, not '" + s + "'");
}

int run(const BenchCliOptions& o) {
  require_shininess(o.shininess, kMinShininess, kMaxShininess, "--n");
  if (!o.quick) {  // --quick replaces both (bench::make_plan)
    if (o.invocations < 64 || o.invocations > (1u << 24)) throw DomainError("--invocations must be in [64, 2^24]");
    if (o.repetitions < 1 || o.repetitions > 1000) throw DomainError("--repetitions must be in [1, 1000]");
  }
  bench::BenchOptions options;
  options.distributions = distributions(o.distribution);
  options.kernels = o.kernels;
  options.shininess = o.shininess;
  options.invocations = o.invocations;
  options.repetitions = o.repetitions;
  options.quick = o.quick;
  options.scaling = !o.no_scaling;
  options.fragment = !o.no_fragment;
  options.assets = o.assets;
  const bench::BenchPlan plan = bench::make_plan(options);
  // The --json is staged now: an unwritable one fails before the work, not after it (io::StagedOutputs).
  io::StagedOutputs outputs;
  if (options.fragment) {  // the fragment scenes (and the buffers they name) are inputs: no output may be one
    std::error_code ec;
    for (auto it = std::filesystem::directory_iterator(o.assets, ec);
         !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
      if (it->is_regular_file(ec)) outputs.protect_input(it->path());
    }
  }
  if (!o.json_path.empty()) outputs.stage(o.json_path);
  VulkanSession session = open_session(o.device, o.validation);
  const vk::Device& device = *session.device;

  bench::BenchProgress progress;
  progress.message = [](const std::string& what) { std::fprintf(stderr, "fcomb bench: %s\n", what.c_str()); };
  progress.section = [&](bench::BenchSection section, const bench::BenchReport& report) {
    switch (section) {
      case bench::BenchSection::device:
        std::printf("device: %s (%s)\nhost CPU: %s (%d vector registers), %s\n\n", report.device.c_str(),
                    report.driver.c_str(), report.cpu.isa.c_str(), report.cpu.vector_registers,
                    report.cpu.model.c_str());
        break;
      case bench::BenchSection::throughput:
        std::printf("%s\n", bench::throughput_table(report.throughput.back()).c_str());
        break;
      case bench::BenchSection::per_pixel:
        std::printf("%s\n", bench::throughput_table(report.per_pixel.back()).c_str());
        break;
      case bench::BenchSection::scaling:
        std::printf("scaling of compute time with work:\n\n%s\n", bench::scaling_table(report).c_str());
        break;
      case bench::BenchSection::fragment:
        std::printf("fragment cost (one sample per pixel):\n\n%s\n", bench::fragment_table(report.fragment).c_str());
        break;
      case bench::BenchSection::fragment_breakdown:
        std::printf("what a fragment pass's time is made of (ratios to pow's pass, same repetition):\n\n%s\n",
                    bench::fragment_breakdown_table(report.fragment_breakdown).c_str());
        break;
      case bench::BenchSection::render_scaling:
        std::printf("render time against resolution (Teapot):\n\n%s\n",
                    bench::fragment_table(report.render_scaling).c_str());
        break;
      case bench::BenchSection::op_counts:
        std::printf("instructions in optimised SPIR-V (glslc -O), per evaluation:\n\n%s\n",
                    bench::op_count_table(report).c_str());
        break;
      case bench::BenchSection::host_cost:
        std::printf("host cost of one material's coefficients (n = %g):\n\n%s\n", o.shininess,
                    bench::host_cost_table(report).c_str());
        break;
    }
  };
  const bench::BenchReport report = bench::run_plan(device, plan, progress);
  session.device->wait_idle();
  auto j = bench::to_json(report);
  j["validation_messages"] = session.validation_messages();
  if (!o.json_path.empty()) outputs.write(o.json_path, j.dump(2) + "\n");
  outputs.commit();
  return o.validation && session.validation_messages() > 0 ? kExitCheckFailed : kExitOk;
}

}  // namespace

Command add_bench_command(CLI::App& app) {
  auto o = std::make_shared<BenchCliOptions>();
  CLI::App* sub = app.add_subcommand("bench", "measure every model's cost on a Vulkan device");
  sub->add_option("--device", o->device, "device selector (see fcomb devices)");
  sub->add_option("--json", o->json_path, "write the full results as JSON");
  sub->add_option("--kernel", o->kernels, "kernel to time (repeatable; default all; empty and blinn_phong always run)");
  sub->add_option("--distribution", o->distribution, "coherent | divergent | both (default both)");
  sub->add_option("--n", o->shininess, "shininess (default 80, the paper's Fig. 1)");
  sub->add_option("--invocations", o->invocations, "invocations per dispatch (default 2^18; 64 evaluations each)");
  sub->add_option("--repetitions", o->repetitions, "timed repetitions (default 15)");
  sub->add_flag("--quick", o->quick, "a tiny run (smoke test): 2^12 invocations, 3 repetitions, short scaling");
  sub->add_flag("--no-scaling", o->no_scaling, "skip the throughput-against-work sweep");
  sub->add_flag("--no-fragment", o->no_fragment, "skip the fragment (render) measurements");
  sub->add_option("--assets", o->assets, "folder with sphere.gltf and teapot.gltf (default the source tree's assets/)");
  sub->add_flag("--validation", o->validation, "enable the validation layers (slows the run; any message fails it)");
  return [o] { return run(*o); };
}

}  // namespace fcomb::cli
