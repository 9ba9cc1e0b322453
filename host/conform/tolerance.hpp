// How far a GPU result may be from the double-precision reference of the same formula, derived from the Vulkan
// precision rules (Vulkan 1.3 spec, "Precision and Operation of SPIR-V Instructions"; shared/notes/vulkan-lavapipe.md):
// add, sub, mul correctly rounded (<= 1 ULP; either neighbour), div 2.5 ULP, exp/exp2 (3 + 2|x|) ULP, log2 3 ULP
// outside [0.5, 2) and 2^-21 absolute inside, pow inherited from exp2(y log2 x), sqrt inherited from
// 1/inversesqrt (2 ULP), fma may be unfused. Denormals may be flushed. The README, "Conformance", walks through it.
#pragma once

#include <vector>

#include "conform/variants.hpp"
#include "models/f_pieces.hpp"
#include "models/model.hpp"

namespace fcomb::conform {

// One acceptable reference value and its tolerance.
struct Expected {
  double value = 0.0;
  double tolerance = 0.0;
};

// The values a correct GPU may return for input x (a cosine for fp32, t = 1 - c for fp16): the reference at x,
// plus, where x lies within the float rounding of a branch threshold (F_COMB's junction, a cubic's tail) or is a
// denormal (which may be flushed to 0), the reference on the other side. A result passes if it is within the
// tolerance of any of them.
std::vector<Expected> expected_values(const Variant& v, const ModelInstance& ref, float x);

// The same for F_PIECES (float32 cosine x) with fit p: the reference cubic_pieces at x, plus, within the rounding
// of s = u k / u_tail to a piece boundary (an integer), the neighbouring piece's value at the same s, and within
// rounding of the tail the other side of the cut. Tolerance: u 2 ULP, the rounded scale 0.5, the product 1, so s
// carries 3.5 ULP, which t = s - i (exact) carries absolutely, moving the cubic by |p'(t)| 3.5 ULP s; Horner on
// the O(1) t-form as cubic_bound (6.5 ULP of sum |a_j| t^j).
std::vector<Expected> expected_pieces_values(const CubicPieces& p, float x);

// The reference input in double: c itself for fp32; for fp16, c = 1 - t with t rounded to float16 and clamped to
// [0, 1] (NaN -> 1), as the shader does.
double reference_cosine(const Variant& v, float x);

// Unit roundoff of the precision, as one ULP of relative error (2^-23, 2^-10).
double ulp(Precision p);

}  // namespace fcomb::conform
