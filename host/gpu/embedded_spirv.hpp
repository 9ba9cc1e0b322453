// The SPIR-V of fcomb's own kernels, compiled from shaders/ at build time and linked into the executable.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string_view>

namespace fcomb::gpu {

// `name` is the compiled file's name, e.g. "evaluate.comp.spv"; throws std::out_of_range if there is none.
std::span<const uint32_t> embedded_spirv(std::string_view name);

}  // namespace fcomb::gpu
