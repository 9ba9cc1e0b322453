// How far a GPU result may be from the double-precision reference of the same formula, derived from the Vulkan
// precision rules (Vulkan 1.3 spec, "Precision and Operation of SPIR-V Instructions"; shared/notes/vulkan-lavapipe.md):
// add, sub, mul correctly rounded (<= 1 ULP; either neighbour), div 2.5 ULP, exp/exp2 (3 + 2|x|) ULP, log2 3 ULP
// outside [0.5, 2) and 2^-21 absolute inside, pow inherited from exp2(y log2 x), sqrt inherited from
// 1/inversesqrt (2 ULP), fma may be unfused. Denormals may be flushed. The README, "Conformance", walks through it.
#pragma once

#include <array>
#include <span>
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

// The same for the BRDF variants (Block::brdf): tuple = (N.L, N.V, N.H, V.H) as uploaded (float), params = the
// block's cubic (alpha^2, F0, -, -) or (A, B, C, F0) as uploaded. Reference: fcomb::cook_torrance / low_abc in
// double at exactly those floats. Tolerance, relative, first order, U = 2^-23 per correctly rounded op as above:
//   Cook-Torrance: (31 + 9.5 |e|) U, e = (1 - c)(1 + c) / (c^2 alpha^2) the Beckmann exponent (c = N.H):
//     e's 6 ops carry 7.5 U relative (1 - c, 1 + c, mul, c^2, c^2 alpha^2: 1 each; div 2.5), i.e. 7.5 U |e|
//     absolute, which exp turns into relative, plus exp's own (3 + 2 |e|); the denominator pi alpha^2 c^2 c^2 5.5
//     (float pi 0.5, 3 mul, c^2 twice) and its division 2.5: D (11 + 9.5 |e|). Schlick F 11 (m = 1 - V.H 1, m^5
//     5 x m's + 3 mul, (1 - F0) 1, product 1, sum 1, all relative to F >= F0 > 0). G 3.5 (div 2.5, mul 1; 2 N.H is
//     exact). The assembly d f g / (4 nl nv): 3 mul, div 2.5 = 5.5.
//   Low ABC: S's bound + 20 U (F 11, G 3.5, 3 mul, div 2.5). S = A pow(w, -C), w = 1 + B x, x = 1 - N.H: w carries
//     dw = U (1 + (B x / w)(1 + [N.H < 0.5])); pow is inherited from exp2(-C log2 w): log2 w carries 2^-21 absolute
//     for w in [0.5, 2), else 3 U |log2 w|, plus dw / ln 2; z = C log2 w adds 1 U |z|; an absolute error dz is a
//     relative ln2 dz of exp2's result, which adds its own (3 + 2 |z|) U; A * 1 U.
// Plus an absolute floor 2^-126 (1 + 1/denominator) (denominator 4 nl nv or nl nv, the floored cosines): any
// intermediate that is a denormal may be flushed to 0, then divided by the denominator.
// Either-side values (a second acceptable result, as at the lobes' thresholds), only where the shader's formula is
// discontinuous: 0 where N.L is a denormal (it may be flushed, and N.L > 0 then fails), and 0 where the Beckmann
// exponent is within its rounding (7.5 U) of the shader's underflow cut e > -87 or past it (the double reference
// cuts at -745 instead; the values it keeps there are below 1e-27). G's min(), the N.L > 0 test on an exact float
// input and the kMinBrdfCosine floors (x > lo ? min(x, 1) : lo) are continuous or exact, so their switch points need
// no second value: min is 1-Lipschitz, and the relative bound of its arguments carries over to its result.
std::vector<Expected> expected_brdf_values(const Variant& v, const std::array<float, 4>& params,
                                           std::span<const float> tuple);

// The reference input in double: c itself for fp32; for fp16, c = 1 - t with t rounded to float16 and clamped to
// [0, 1] (NaN -> 1), as the shader does.
double reference_cosine(const Variant& v, float x);

// Unit roundoff of the precision, as one ULP of relative error (2^-23, 2^-10).
double ulp(Precision p);

}  // namespace fcomb::conform
