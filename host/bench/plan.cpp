#include "bench/plan.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "bench/bench_spirv.hpp"
#include "bench/fragment.hpp"
#include "bench/host_cost.hpp"
#include "bench/opcount.hpp"
#include "models/domain.hpp"

namespace fcomb::bench {

namespace fs = std::filesystem;

BenchPlan make_plan(BenchOptions o) {
  if (o.quick) {
    o.invocations = 1u << 12;
    o.repetitions = 3;
  }
  BenchPlan plan;
  if (o.kernels.empty()) {
    plan.kernels = all_kernels(true);
  } else {
    for (const char* required : {"empty", "blinn_phong"}) {
      if (std::find(o.kernels.begin(), o.kernels.end(), required) == o.kernels.end())
        o.kernels.insert(o.kernels.begin(), required);
    }
    for (const auto& name : o.kernels) {
      auto k = find_kernel(name);
      if (!k) throw DomainError("unknown benchmark kernel '" + name + "'");
      plan.kernels.push_back(*k);
    }
  }
  plan.options = std::move(o);
  return plan;
}

BenchReport run_plan(const vk::Device& device, const BenchPlan& plan, const BenchProgress& on) {
  const BenchOptions& o = plan.options;
  auto progress = [&](const std::string& what) {
    if (on.message) on.message(what);
  };
  BenchReport report;
  auto done = [&](BenchSection s) {
    if (on.section) on.section(s, report);
  };
  std::vector<Kernel> kernels = plan.kernels;
  if (!device.enabled_features().shader_float16) {
    std::erase_if(kernels, [](const Kernel& k) { return k.fp16; });
    progress("no shaderFloat16 on this device; float16 kernels skipped");
  }

  report.device = device.info().name;
  report.driver = device.info().driver_info;
  report.cpu = host_cpu();
  done(BenchSection::device);
  for (auto d : o.distributions) {
    ThroughputOptions t;
    t.kernels = kernels;
    t.shininess = o.shininess;
    t.invocations = o.invocations;
    t.repetitions = o.repetitions;
    t.warmup = o.quick ? 1 : 2;
    t.distribution = d;
    t.progress = [&](const std::string& s) {
      progress(fmt::format("{} inputs, {}", d == Distribution::coherent ? "coherent" : "divergent", s));
    };
    report.throughput.push_back(measure_throughput(device, t));
    done(BenchSection::throughput);
  }
  // Per-pixel cost (issue 13): the block from n once per pixel, the lobe once per light, against pow with the
  // same number of lights in the same run; per-material F_COMB and minimax beside them, and the fast pow, which
  // takes n per pixel as pow does.
  for (uint32_t lights : {1u, 4u}) {
    ThroughputOptions t;
    for (const char* name : {"empty", "blinn_phong", "fast_pow", "f_comb", "f_comb_minimax", "f_comb_minimax_pp",
                             "f_comb_minimax_pp_both", "f_comb_minimax_pp_one_segment"}) {
      t.kernels.push_back(*find_kernel(name));
    }
    t.shininess = o.shininess;
    t.invocations = o.invocations;
    t.repetitions = o.repetitions;
    t.warmup = o.quick ? 1 : 2;
    t.lights = lights;
    t.progress = [&](const std::string& s) { progress(fmt::format("per pixel, {} light(s), {}", lights, s)); };
    report.per_pixel.push_back(measure_throughput(device, t));
    done(BenchSection::per_pixel);
  }
  if (o.scaling) {
    // Throughput against work: 2^16 .. 2^26 evaluations (64 per invocation), pow and F_COMB with the baseline.
    const int top = o.quick ? 18 : 26;
    for (int e = 16; e <= top; e += 2) {
      ThroughputOptions t;
      t.kernels = {*find_kernel("empty"), *find_kernel("blinn_phong"), *find_kernel("f_comb")};
      t.shininess = o.shininess;
      t.iterations = 64;
      t.invocations = 1u << (e - 6);
      t.repetitions = o.quick ? 2 : 7;
      t.warmup = 1;
      progress(fmt::format("scaling: 2^{} evaluations", e));
      for (const auto& k : measure_throughput(device, t).kernels) {
        report.scaling.push_back({k.kernel.name, std::ldexp(1.0, e), k.time_ns, k.evaluations_per_second});
      }
    }
    done(BenchSection::scaling);
  }
  if (o.fragment && !fragment_available()) progress("fragment measurements skipped: this build has no renderer");
  if (o.fragment && fragment_available()) {
    // Fragment cost: a full-screen shading pass (inside a sphere's silhouette) and the Teapot, 1 sample per pixel,
    // each with its no-specular floor (measure_fragment adds it).
    const std::vector<std::string> models{"blinn_phong", "fast_pow", "schlick", "spherical_gaussian", "f_kv",
                                          "f_kub",       "f_kub2",   "f_comb",  "f_comb_fit",         "f_comb_minimax"};
    const std::vector<FragmentScene> scenes{{"fullscreen", fs::path(o.assets) / "sphere.gltf", true},
                                            {"teapot", fs::path(o.assets) / "teapot.gltf", false}};
    FragmentOptions f;
    f.models = models;
    f.shininess = o.shininess;
    f.width = f.height = o.quick ? 128 : 1024;
    f.repetitions = o.quick ? 2 : 9;
    f.warmup = 1;
    f.progress = progress;
    for (const FragmentScene& scene : scenes) {
      const auto rows = measure_fragment(device, scene, f);
      report.fragment.insert(report.fragment.end(), rows.begin(), rows.end());
    }
    done(BenchSection::fragment);
    for (const FragmentScene& scene : scenes) {  // the same scenes and size, taken apart
      const auto rows = measure_fragment_breakdown(device, scene, f);
      report.fragment_breakdown.insert(report.fragment_breakdown.end(), rows.begin(), rows.end());
    }
    done(BenchSection::fragment_breakdown);
    if (o.scaling) {
      for (uint32_t side : o.quick ? std::vector<uint32_t>{64, 128} : std::vector<uint32_t>{256, 512, 1024, 2048}) {
        FragmentOptions sized = f;
        sized.models = {"blinn_phong", "f_comb"};
        sized.width = sized.height = side;
        sized.repetitions = o.quick ? 2 : 5;
        const auto rows = measure_fragment(device, scenes[1], sized);
        report.render_scaling.insert(report.render_scaling.end(), rows.begin(), rows.end());
      }
      done(BenchSection::render_scaling);
    }
  }
  for (const auto& k : all_kernels(false)) {
    report.op_counts.emplace_back(k.name, count_ops(gpu::bench_spirv(fmt::format("opcount_{}.spv", k.model_id))));
  }
  done(BenchSection::op_counts);
  progress("host coefficient cost");
  // Every catalogue lobe that takes host coefficients, for each source it has.
  for (Model m : kAllModels) {
    if (!has_coefficients(m)) continue;
    for (auto s : {CoeffSource::exact, CoeffSource::paper_closed_form, CoeffSource::paper_fit}) {
      if (!supports_source(m, s)) continue;
      report.host_cost.push_back({std::string(to_string(m)), std::string(to_string(s)),
                                  coefficient_cost_ns(m, o.shininess, s, o.quick ? 3 : 15, o.quick ? 10 : 200)});
    }
  }
  done(BenchSection::host_cost);
  return report;
}

}  // namespace fcomb::bench
