// The per-material parameter block the shaders read (GLSL struct FcombLobe in shaders/include/fcomb/lobe.glsl),
// filled from a model instance's host-computed coefficients.
#pragma once

#include <cstddef>

#include "models/model.hpp"

namespace fcomb::gpu {

// Mirrors `struct FcombLobe { vec4 cubic; vec4 epicenter; vec4 shape; }`: vec4 members only, so the layout is
// the same under std140 (UBO) and std430 (SSBO, push constants), and arrays of it have a 48-byte stride.
struct alignas(16) LobeParams {
  float cubic[4];      // b0..b3: the cubic in u = n (1 - c) (F_KUB, F_KUB2, F_COMB's falloff)
  float epicenter[4];  // F_COMB's F_KV part as a cubic in u: 1, -(0.786 + 1/n), 0.786/n, 0
  float shape[4];      // n, u_tail, u_connect, 0
};
static_assert(offsetof(LobeParams, cubic) == 0);
static_assert(offsetof(LobeParams, epicenter) == 16);
static_assert(offsetof(LobeParams, shape) == 32);
static_assert(sizeof(LobeParams) == 48);

// The block for one instance. Models without coefficients only fill shape.x = n; F_KUB/F_KUB2 have
// u_connect = -1 (never true); the minimax F_COMB fills it as F_COMB (its quadratic as the epicenter). Conversion to float rounds each value to nearest.
LobeParams lobe_params(const ModelInstance& m);

// The GLSL model id (FCOMB_MODEL_* in lobe.glsl): fcomb::Model's order up to F_COMB (7), then the in-shader
// fits variant (8, no Model of its own) and the minimax F_COMB (9).
inline constexpr int kGlslModelFcombFit = 8;
inline int glsl_model_id(Model m) { return m == Model::f_comb_minimax ? 9 : static_cast<int>(m); }
// The physically based BRDFs (#define FCOMB_MODEL_COOK_TORRANCE / _LOW_ABC in shaders/include/fcomb/
// cook_torrance.glsl, low_abc.glsl): no Model of their own, their parameters are not a lobe's.
inline constexpr int kGlslModelCookTorrance = 20;
inline constexpr int kGlslModelLowAbc = 21;

}  // namespace fcomb::gpu
