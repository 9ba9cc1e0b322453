// The whole `fcomb bench` run: which kernels, input distributions, sweeps and scenes, and how much work each
// takes (--quick shrinks all of it). make_plan resolves the options before any device is opened; run_plan
// measures the plan on a device and returns the report, telling the caller as each section's results come in.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "bench/bench_report.hpp"
#include "bench/kernels.hpp"
#include "bench/throughput.hpp"
#include "fcomb/vk/device.hpp"

namespace fcomb::bench {

struct BenchOptions {
  std::vector<std::string> kernels;  // kernel names; empty: all (empty and blinn_phong are always added)
  std::vector<Distribution> distributions{Distribution::coherent, Distribution::divergent};
  double shininess = 80.0;
  uint32_t invocations = 1u << 18;  // per throughput dispatch, 64 evaluations each
  uint32_t repetitions = 15;        // timed throughput repetitions
  bool quick = false;               // a smoke test: 2^12 invocations, 3 repetitions, short sweeps, small frames
  bool scaling = true;              // the throughput-against-work and render-against-resolution sweeps
  bool fragment = true;             // the fragment (render) measurements
  std::filesystem::path assets;     // folder with sphere.gltf and teapot.gltf
};

struct BenchPlan {
  BenchOptions options;         // with --quick's invocations and repetitions applied
  std::vector<Kernel> kernels;  // resolved; float16 ones are dropped by run_plan on a device without it
};

// Throws fcomb::DomainError for an unknown kernel name.
BenchPlan make_plan(BenchOptions options);

// The report's parts, in the order run_plan fills them.
enum class BenchSection {
  device,              // device and driver
  throughput,          // one more entry of throughput (one per distribution)
  per_pixel,           // one more entry of per_pixel (1 light, then 4 lights)
  scaling,             // only with options.scaling
  fragment,            // only with options.fragment
  fragment_breakdown,  // only with options.fragment
  render_scaling,      // only with options.fragment and options.scaling
  op_counts,
  host_cost,
};

struct BenchProgress {
  std::function<void(const std::string&)> message;                // a progress line; may be empty
  std::function<void(BenchSection, const BenchReport&)> section;  // a section is complete; may be empty
};

// Render errors (an unreadable scene in `assets`) throw render::InputError; Vulkan failures vk::Error.
BenchReport run_plan(const vk::Device& device, const BenchPlan& plan, const BenchProgress& progress = {});

}  // namespace fcomb::bench
