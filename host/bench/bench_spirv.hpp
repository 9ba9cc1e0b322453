// The SPIR-V of the benchmark's kernels (shaders/bench/), compiled at build time and linked into fcomb.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string_view>

namespace fcomb::gpu {

// "throughput.comp.spv", "throughput_f16.comp.spv", "opcount_<model id>.spv"; std::out_of_range if unknown.
std::span<const uint32_t> bench_spirv(std::string_view name);

}  // namespace fcomb::gpu
