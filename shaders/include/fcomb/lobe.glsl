// fcomb lobe basics: model ids, the per-material parameter block, the clamped cosine and u = n (1 - c).
// Library GLSL: no #version, no bindings; Vulkan GLSL 450, GLSL ES 3.00 (WebGL2) and later. Include with
// GL_GOOGLE_include_directive, or use the single-file build.
#ifndef FCOMB_LOBE_GLSL
#define FCOMB_LOBE_GLSL

// GLSL ES 1.00 (WebGL 1; a shader with no #version) lacks what the pack uses (mix with a bvec, bit casts and shifts,
// switch): one readable error here instead of two dozen unrelated ones further down.
#if defined(GL_ES) && __VERSION__ < 300
#error fcomb needs GLSL ES 3.00 or later (WebGL2: start the shader with #version 300 es) or GLSL 450
#endif

// Model ids: the catalogue's (host/models/catalogue.hpp, one row per id; tests/glsl/glsl_ids_test.cpp checks
// both ways, and CMake reads the op-count kernels' ids from these #defines).
#define FCOMB_MODEL_BLINN_PHONG 0
#define FCOMB_MODEL_PHONG 1
#define FCOMB_MODEL_SCHLICK 2
#define FCOMB_MODEL_SPHERICAL_GAUSSIAN 3
#define FCOMB_MODEL_F_KV 4
#define FCOMB_MODEL_F_KUB 5
#define FCOMB_MODEL_F_KUB2 6
#define FCOMB_MODEL_F_COMB 7
// F_COMB with its coefficients evaluated in the shader from n (the paper's power-of-two fits), for shininess
// that varies per pixel. Costlier; valid for n in [5, 256] (n is clamped into that range).
#define FCOMB_MODEL_F_COMB_FIT 8
// F_COMB's shape with coefficients, junction and tail fitted by minimax on the host (fcomb's own; README).
#define FCOMB_MODEL_F_COMB_MINIMAX 9
// The minimax F_COMB with its block computed in the shader from a per-pixel n (fcomb_f_comb_minimax_from_n).
#define FCOMB_MODEL_F_COMB_MINIMAX_PP 10
// c^n by exp2(n log2 c) with two pinned minimax cubics and bit operations (fast_pow.glsl; fcomb's own).
#define FCOMB_MODEL_FAST_POW 11

// One material's lobe in u = n (1 - c): a head up to a junction, a tail up to a cut, 0 beyond. Written by the host
// (fcomb::gpu::lobe_params; fcomb::gpu::LobeParams mirrors it, std140 and std430 alike), or in the shader from n
// for the per-pixel minimax F_COMB (fcomb_f_comb_minimax_from_n):
//   cubic = the tail. (b0, b1, b2, b3), the stable form p(u) = b0 + u (b1 + u (b2 + u b3)) (F_KUB, F_KUB2, the
//           minimax F_COMB's falloff); F_COMB: (q0, q1, q2, 0), F_KUB2's cubic divided by c = 1 - u/n, so that
//           the falloff is c (q0 + q1 u + q2 u^2). 0 for the models without coefficients.
//   epicenter = the head. The minimax F_COMB's quadratic (1, a1, a2, 0); F_COMB: (1, -0.786, 0, 0), F_KV as
//           c (1 - 0.786 u) (fcomb_f_comb takes these from constants). Models without a head (unread): F_KV as a
//           cubic in u, (1, -(0.786 + 1/n), 0.786/n, 0), so that every block of the same n is the same bytes.
//   shape = (n, u_tail, u_junction, 0): shininess, the cut (0 for u >= u_tail), the junction (the head for
//           u <= u_junction; -1, never true, without a head). Models without coefficients: (n, n, -1, 0).
struct FcombLobe {
  vec4 cubic;
  vec4 epicenter;
  vec4 shape;
};

// c = cos(angle) clamped to [0, 1]. NaN and c <= 0 give 0 (the comparison is false for NaN); c > 1 from
// unnormalised vectors gives 1. Cost: 1 cmp, 1 min, 1 select.
float fcomb_clamp_cosine(float c) {
  return c > 0.0 ? min(c, 1.0) : 0.0;
}

// u = n (1 - c) for c in [0, 1]. 1 - c is exact for c in [0.5, 1] (Sterbenz), so u carries one rounding.
// Written as n * (1 - c), never n - n c, which cancels near c = 1. Cost: 1 add, 1 mul.
float fcomb_lobe_u(float c, float n) {
  return n * (1.0 - c);
}

// u = n (1 - c) straight from an unclamped c, for the cubic models: c > 1 (unnormalised vectors) gives u = 0, the
// peak; c <= 0 gives u >= n, which is past every cubic's tail (u_tail < n), so 0; NaN stays NaN and fails every
// later comparison, so 0 too. Cheaper than clamping c first. Cost: 1 add, 1 mul, 1 cmp, 1 select.
float fcomb_lobe_u_from_cosine(float c, float n) {
  float u = n * (1.0 - c);
  return u < 0.0 ? 0.0 : u;
}

#endif  // FCOMB_LOBE_GLSL
