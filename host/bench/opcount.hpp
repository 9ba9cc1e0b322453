// Instruction counts per model from optimised SPIR-V (glslc -O with the model fixed at compile time): what the
// driver's compiler starts from. Drivers may fuse (mul + add -> fma) or expand (pow -> log2, mul, exp2) further.
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <string>

namespace fcomb::bench {

struct OpCounts {
  int add_mul = 0;         // FAdd, FSub, FMul, FNegate, VectorTimesScalar
  int fma = 0;             // GLSL.std.450 Fma (glslc forms these from a * b + c)
  int div = 0;             // FDiv
  int min_max_clamp = 0;   // FMin, FMax, FClamp, FAbs (and N* forms), SClamp/SMin/SMax/U* (F_PIECES' index)
  int transcendental = 0;  // Pow, Exp, Exp2, Log, Log2, Sqrt, InverseSqrt, Sin, Cos
  int compare = 0;         // FOrd* / FUnord*
  int select = 0;          // OpSelect
  int branch = 0;          // OpBranchConditional, OpSwitch
  int convert = 0;         // FConvert (float16 <-> float32), ConvertFToS/SToF/FToU/UToF (F_PIECES' index)
  // Not counted: loads (F_PIECES' computed-index read of its coefficients is in the timing, not here).
  int total() const {
    return add_mul + fma + div + min_max_clamp + transcendental + compare + select + branch + convert;
  }
};

// Throws std::invalid_argument for a malformed module.
OpCounts count_ops(std::span<const uint32_t> spirv);

}  // namespace fcomb::bench
