// `fcomb bench`: every model's cost on the device (compute throughput, op counts, host coefficient cost, scaling).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <memory>

#include <fmt/format.h>

#include "bench/bench_report.hpp"
#include "bench/bench_spirv.hpp"
#include "bench/fragment.hpp"
#include "bench/host_cost.hpp"
#include "bench/kernels.hpp"
#include "bench/opcount.hpp"
#include "bench/throughput.hpp"
#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/output_files.hpp"
#include "cli/vulkan_session.hpp"
#include "models/domain.hpp"

namespace fcomb::cli {
namespace {

namespace fs = std::filesystem;

struct BenchOptions {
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

int run(BenchOptions o) {
  require_shininess(o.shininess, kMinShininess, kMaxShininess, "--n");
  if (o.quick) {
    o.invocations = 1u << 12;
    o.repetitions = 3;
  }
  if (o.invocations < 64 || o.invocations > (1u << 24)) throw DomainError("--invocations must be in [64, 2^24]");
  if (o.repetitions < 1 || o.repetitions > 1000) throw DomainError("--repetitions must be in [1, 1000]");
  const auto dists = distributions(o.distribution);
  std::vector<bench::Kernel> kernels;
  if (o.kernels.empty()) {
    kernels = bench::all_kernels(true);
  } else {
    for (const char* required : {"empty", "blinn_phong"}) {
      if (std::find(o.kernels.begin(), o.kernels.end(), required) == o.kernels.end()) o.kernels.insert(o.kernels.begin(), required);
    }
    for (const auto& name : o.kernels) {
      auto k = bench::find_kernel(name);
      if (!k) throw DomainError("unknown benchmark kernel '" + name + "'");
      kernels.push_back(*k);
    }
  }
  VulkanSession session = open_session(o.device, o.validation);
  const vk::Device& device = *session.device;
  if (!device.enabled_features().shader_float16) {
    std::erase_if(kernels, [](const bench::Kernel& k) { return k.fp16; });
    std::fprintf(stderr, "fcomb bench: no shaderFloat16 on this device; float16 kernels skipped\n");
  }
  auto progress = [](const std::string& what) { std::fprintf(stderr, "fcomb bench: %s\n", what.c_str()); };

  bench::BenchReport report;
  report.device = device.info().name;
  report.driver = device.info().driver_info;
  std::printf("device: %s (%s)\n\n", report.device.c_str(), report.driver.c_str());
  for (auto d : dists) {
    bench::ThroughputOptions t;
    t.kernels = kernels;
    t.shininess = o.shininess;
    t.invocations = o.invocations;
    t.repetitions = o.repetitions;
    t.warmup = o.quick ? 1 : 2;
    t.distribution = d;
    t.progress = [&](const std::string& s) {
      progress(fmt::format("{} inputs, {}", d == bench::Distribution::coherent ? "coherent" : "divergent", s));
    };
    report.throughput.push_back(bench::measure_throughput(device, t));
    std::printf("%s\n", bench::throughput_table(report.throughput.back()).c_str());
  }
  if (!o.no_scaling) {
    // Throughput against work: 2^16 .. 2^26 evaluations (64 per invocation), pow and F_COMB with the baseline.
    const int top = o.quick ? 18 : 26;
    for (int e = 16; e <= top; e += 2) {
      bench::ThroughputOptions t;
      t.kernels = {*bench::find_kernel("empty"), *bench::find_kernel("blinn_phong"), *bench::find_kernel("f_comb")};
      t.shininess = o.shininess;
      t.iterations = 64;
      t.invocations = 1u << (e - 6);
      t.repetitions = o.quick ? 2 : 7;
      t.warmup = 1;
      progress(fmt::format("scaling: 2^{} evaluations", e));
      for (const auto& k : bench::measure_throughput(device, t).kernels) {
        report.scaling.push_back({k.kernel.name, std::ldexp(1.0, e), k.time_ns, k.evaluations_per_second});
      }
    }
    std::printf("scaling of compute time with work:\n\n%s\n", bench::scaling_table(report).c_str());
  }
  if (!o.no_fragment) {
    // Fragment cost: a full-screen shading pass (inside a sphere's silhouette) and the Teapot, 1 sample per pixel.
    const std::vector<std::string> models{"blinn_phong", "schlick", "spherical_gaussian", "f_kv", "f_kub", "f_kub2",
                                          "f_comb", "f_comb_fit", "f_comb_minimax"};
    const uint32_t size = o.quick ? 128 : 1024;
    for (const bench::FragmentScene& scene :
         {bench::FragmentScene{"fullscreen", fs::path(o.assets) / "sphere.gltf", true},
          bench::FragmentScene{"teapot", fs::path(o.assets) / "teapot.gltf", false}}) {
      bench::FragmentOptions f;
      f.models = models;
      f.shininess = o.shininess;
      f.width = f.height = size;
      f.repetitions = o.quick ? 2 : 9;
      f.warmup = 1;
      f.progress = progress;
      const auto rows = bench::measure_fragment(device, scene, f);
      report.fragment.insert(report.fragment.end(), rows.begin(), rows.end());
    }
    std::printf("fragment cost (one sample per pixel):\n\n%s\n", bench::fragment_table(report.fragment).c_str());
    if (!o.no_scaling) {
      for (uint32_t side : o.quick ? std::vector<uint32_t>{64, 128} : std::vector<uint32_t>{256, 512, 1024, 2048}) {
        bench::FragmentOptions f;
        f.models = {"blinn_phong", "f_comb"};
        f.shininess = o.shininess;
        f.width = f.height = side;
        f.repetitions = o.quick ? 2 : 5;
        f.warmup = 1;
        f.progress = progress;
        const auto rows = bench::measure_fragment(device, {"teapot", fs::path(o.assets) / "teapot.gltf", false}, f);
        report.render_scaling.insert(report.render_scaling.end(), rows.begin(), rows.end());
      }
      std::printf("render time against resolution (Teapot):\n\n%s\n", bench::fragment_table(report.render_scaling).c_str());
    }
  }
  for (const auto& k : bench::all_kernels(false)) {
    report.op_counts.emplace_back(k.name, bench::count_ops(gpu::bench_spirv(fmt::format("opcount_{}.spv", k.model_id))));
  }
  std::printf("instructions in optimised SPIR-V (glslc -O), per evaluation:\n\n%s\n", bench::op_count_table(report).c_str());
  progress("host coefficient cost");
  for (Model m : {Model::f_kub, Model::f_kub2, Model::f_comb}) {
    for (auto s : {CoeffSource::exact, CoeffSource::paper_closed_form, CoeffSource::paper_fit}) {
      if (!supports_source(m, s)) continue;
      report.host_cost.push_back({std::string(to_string(m)), std::string(to_string(s)),
                                  bench::coefficient_cost_ns(m, o.shininess, s, o.quick ? 3 : 15, o.quick ? 10 : 200)});
    }
  }
  std::printf("host cost of one material's coefficients (n = %g):\n\n%s\n", o.shininess,
              bench::host_cost_table(report).c_str());
  session.device->wait_idle();
  auto j = bench::to_json(report);
  j["validation_messages"] = session.validation_messages();
  if (!o.json_path.empty()) write_file_atomically(o.json_path, j.dump(2) + "\n");
  return o.validation && session.validation_messages() > 0 ? kExitCheckFailed : kExitOk;
}

}  // namespace

Command add_bench_command(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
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
