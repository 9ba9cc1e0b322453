// The per-material parameter block the shaders read (GLSL struct FcombLobe in shaders/include/fcomb/lobe.glsl),
// filled from a model instance's host-computed coefficients.
#pragma once

#include <cstddef>

#include "models/model.hpp"

namespace fcomb::gpu {

// Mirrors `struct FcombLobe { vec4 cubic; vec4 epicenter; vec4 shape; }`: vec4 members only, so the layout is
// the same under std140 (UBO) and std430 (SSBO, push constants), and arrays of it have a 48-byte stride.
struct alignas(16) LobeParams {
  float cubic[4];      // b0..b3: the cubic in u = n (1 - c) (F_KUB, F_KUB2, the minimax F_COMB's falloff);
                       // F_COMB: q0, q1, q2, 0 with F_KUB2 = c (q0 + q1 u + q2 u^2) (LobeShape::c_factored)
  float epicenter[4];  // the minimax F_COMB's head quadratic; F_COMB: its F_KV = c (1 - 0.786 u) as 1, -0.786,
                       // 0, 0; other models: F_KV as a cubic in u, 1, -(0.786 + 1/n), 0.786/n, 0 (unread)
  float shape[4];      // n, u_tail, u_junction (-1: no head), 0
};
static_assert(offsetof(LobeParams, cubic) == 0);
static_assert(offsetof(LobeParams, epicenter) == 16);
static_assert(offsetof(LobeParams, shape) == 32);
static_assert(sizeof(LobeParams) == 48);

// The block for one instance: its LobeShape (head as epicenter, tail as cubic, (n, u_tail, u_junction) as shape;
// a c-factored shape's quotients instead of its cubics).
// Models without coefficients get shape = (n, n, -1, 0) and the F_KV epicenter, and read only shape.x = n;
// F_KUB/F_KUB2 have u_junction = -1 (never true). Conversion to float rounds each value to nearest.
LobeParams lobe_params(const ModelInstance& m);

// The GLSL model id (FCOMB_MODEL_* in shaders/include/fcomb/), the catalogue row's.
constexpr int glsl_model_id(Model m) { return catalogue_entry(m).glsl_id; }
inline constexpr int kGlslModelFcombFit = find_catalogue_entry("f_comb_fit")->glsl_id;
inline constexpr int kGlslModelCookTorrance = find_catalogue_entry("cook_torrance")->glsl_id;
inline constexpr int kGlslModelLowAbc = find_catalogue_entry("low_abc")->glsl_id;

}  // namespace fcomb::gpu
