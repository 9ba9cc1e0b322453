// fcomb's fast pow: c^n as exp2(n log2 c) with both functions replaced by pinned minimax cubics (why:
// docs/lavapipe-costs.md, finding 4), the double-precision formula of fcomb_fast_pow
// (shaders/include/fcomb/fast_pow.glsl): the same split of c into exponent and mantissa, the same cubics
// (fast_pow_constants.hpp, float32 values), the same floor at 2^-127.
// On the GPU the split and the exponent add are bit operations; here frexp and ldexp do them exactly for normal c.
// A denormal c (below 2^-126) has no normal exponent to split: the shader's bit arithmetic reads it as
// 2^-127 (1 + x') or 2^-126 (1 + x') with a garbage x'; that is mirrored from the float's bits below.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "fast_pow_constants.hpp"
#include "lobe_variable.hpp"

namespace fcomb {

// float(sqrt(1/2)) = 0x3F3504F3: the mantissa's split point, as the shader has it.
inline constexpr double kFastPowSplit = 0x1.6a09e6p-1;
// Max |fast_pow(c, n) - c^n| over n in [1, 10000] at float c (tests/fast_pow_test.cpp), and the a-priori
// bound it sits under: the log2 fit's relative error / e + the exp2 fit's relative error (fast_pow.glsl).
inline constexpr double kFastPowMaxError = 2.2e-4;
inline constexpr double kFastPowBound = 4.87e-4 / 2.718281828459045 + 1.04e-4;

// The two cubics: log2(1 + x) ~ x p(x) on [split - 1, 2 split - 1), 2^f ~ q(f) on [0, 1).
inline double fast_pow_x_p(double x) {
  using namespace fast_pow_constants;
  return x * (kLog2P[0] + x * (kLog2P[1] + x * (kLog2P[2] + x * kLog2P[3])));
}
inline double fast_pow_q(double f) {
  using namespace fast_pow_constants;
  return 1.0 + f * (kExp2Q[0] + f * (kExp2Q[1] + f * kExp2Q[2]));
}

// c = 2^e (1 + x) with 1 + x in [split, 2 split), as the shader splits c's bits (c > 0).
struct FastPowSplit {
  double e, x;
};
inline FastPowSplit fast_pow_split(double c) {
  if (c < 0x1p-126) {  // denormal: the shader's bit arithmetic, on the float's bits
    const int32_t bits = std::bit_cast<int32_t>(static_cast<float>(c));
    const int32_t eb = (bits - 0x3F3504F3) >> 23;
    const int32_t mbits = static_cast<int32_t>(static_cast<uint32_t>(bits) - (static_cast<uint32_t>(eb) << 23));
    return {static_cast<double>(eb), static_cast<double>(std::bit_cast<float>(mbits)) - 1.0};
  }
  int e = 0;
  double m = std::frexp(c, &e);  // c = m 2^e, m in [0.5, 1): below the split, move m into [1, 2 split)
  if (m < kFastPowSplit) {
    m *= 2.0;
    e -= 1;
  }
  return {static_cast<double>(e), m - 1.0};
}

// log2 c = e + x p(x).
inline double fast_pow_log2(double c) {
  const FastPowSplit s = fast_pow_split(c);
  return s.e + fast_pow_x_p(s.x);
}

// 2^y = 2^i q(f) for y <= 0, y floored at -127. For i = -127 the shader's exponent bits are 0 and q's mantissa bits
// read as the denormal (q - 1) 2^-126: 0 at f = 0. Mirrored here so the two agree bit for bit in that corner.
inline double fast_pow_exp2(double y) {
  y = std::max(y, -127.0);
  const double i = std::floor(y), q = fast_pow_q(y - i);
  return i <= -127.0 ? std::ldexp(q - 1.0, -126) : std::ldexp(q, static_cast<int>(i));
}

// Domain: any c (clamped), n >= 1. 0 at c = 0 (the shader's 2^-127 q(0) is 0; here log2 0 would be -inf).
inline double fast_pow(double c, double n) {
  c = clamp_cosine(c);
  if (c == 0.0) return 0.0;
  return fast_pow_exp2(n * fast_pow_log2(c));
}

}  // namespace fcomb
