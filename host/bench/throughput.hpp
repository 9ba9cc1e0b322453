// Compute throughput per model: an ALU-bound kernel timed with timestamp queries, models interleaved within each
// repetition so that the machine's drift hits them alike, and ratios to pow taken within the same repetition.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "bench/kernels.hpp"
#include "bench/stats.hpp"
#include "fcomb/vk/device.hpp"

namespace fcomb::bench {

enum class Distribution {
  coherent,   // invocation i has u rising with i: neighbouring lanes agree, like neighbouring pixels
  divergent,  // the same inputs shuffled: every SIMD group straddles F_COMB's junction
};

struct ThroughputOptions {
  std::vector<Kernel> kernels;  // must include "blinn_phong" for ratios and "empty" for net cost
  double shininess = 80.0;
  uint32_t invocations = 1u << 18;
  uint32_t iterations = 64;  // evaluations per invocation
  uint32_t repetitions = 15;
  uint32_t warmup = 2;  // repetitions run and discarded first
  Distribution distribution = Distribution::coherent;
  // 0: the one-lobe kernel (throughput.comp). 1 or 4: the per-pixel kernel (throughput_pp.comp): per pixel, the
  // per-pixel models compute their block from n once, then every model evaluates `lights` lobes; iterations
  // then count pixels, and evaluations_per_second counts pixels too.
  uint32_t lights = 0;
  std::function<void(const std::string&)> progress;  // may be empty
};

struct KernelResult {
  Kernel kernel;
  Stats time_ns;                        // per dispatch
  Stats ratio_to_pow;                   // time / blinn_phong's time in the same repetition
  Stats net_ratio_to_pow;               // (time - empty) / (pow - empty), same repetition
  double evaluations_per_second = 0.0;  // at the median time
  double checksum = 0.0;                // sum of the results: proves the work was done and not optimised out
};

struct ThroughputResult {
  ThroughputOptions options;
  std::vector<KernelResult> kernels;
};

// Throws std::invalid_argument if blinn_phong or empty is missing or a count is 0.
ThroughputResult measure_throughput(const vk::Device& device, const ThroughputOptions& options);

// u of each invocation's first evaluation: [0, 1.25 u_tail] across the highlight and into the zero tail.
std::vector<float> benchmark_cosines(double shininess, uint32_t count, Distribution d);

}  // namespace fcomb::bench
