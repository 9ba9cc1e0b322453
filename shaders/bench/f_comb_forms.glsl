#ifndef FCOMB_BENCH_F_COMB_FORMS_GLSL
#define FCOMB_BENCH_F_COMB_FORMS_GLSL
// The ways F_COMB can be written, for the benchmark to compare with the library's c q(u) form (fcomb_f_comb).
// Not part of the library: they compute the same function. They read F_COMB's sides as cubics in u, which the
// kernel rebuilds from the library's block (fcomb_bench_f_comb_cubics); the block is uniform, so that work is
// done once per invocation, not per evaluation, and the timings are of the evaluation alone.
#include "fcomb/cubic.glsl"
#include "fcomb/f_kv.glsl"

// F_COMB's block with its sides as cubics in u (the two-cubic block the library used until issue 14): the tail
// p(u) = (1 - u/n)(q0 + q1 u + q2 u^2) multiplied out, the head F_KV = c (1 - 0.786 u) likewise.
FcombLobe fcomb_bench_f_comb_cubics(FcombLobe lobe) {
  float inv_n = 1.0 / lobe.shape.x;
  vec3 q = lobe.cubic.xyz;
  FcombLobe cubics = lobe;
  cubics.cubic = vec4(q.x, q.y - q.x * inv_n, q.z - q.y * inv_n, -q.z * inv_n);
  cubics.epicenter = vec4(1.0, -(FCOMB_F_KV_SLOPE + inv_n), FCOMB_F_KV_SLOPE * inv_n, 0.0);
  return cubics;
}

// The library's form until issue 14: the two-cubic coefficient select and one three-step Horner.
float fcomb_f_comb_select(float c, FcombLobe lobe) {
  return fcomb_two_cubic_lobe(c, fcomb_bench_f_comb_cubics(lobe));
}

// As the paper describes it: if in the epicenter, F_KV, else F_KUB2. Lanes on both sides of the junction
// execute both paths. Cost: the cheaper side or both, plus a divergent branch.
float fcomb_f_comb_branch(float c, FcombLobe lobe) {
  FcombLobe cubics = fcomb_bench_f_comb_cubics(lobe);
  c = fcomb_clamp_cosine(c);
  float u = fcomb_lobe_u(c, cubics.shape.x);
  if (u <= cubics.shape.z) {
    return max(0.0, c * (1.0 - FCOMB_F_KV_SLOPE * u));
  }
  return fcomb_cubic_lobe(u, cubics.cubic, cubics.shape.y);
}

// Both sides evaluated, the result selected: no branch, but both polynomials' cost.
float fcomb_f_comb_both(float c, FcombLobe lobe) {
  FcombLobe cubics = fcomb_bench_f_comb_cubics(lobe);
  c = fcomb_clamp_cosine(c);
  float u = fcomb_lobe_u(c, cubics.shape.x);
  float kv = max(0.0, c * (1.0 - FCOMB_F_KV_SLOPE * u));
  float cubic = fcomb_cubic_lobe(u, cubics.cubic, cubics.shape.y);
  return u <= cubics.shape.z ? kv : cubic;
}

// Both sides evaluated in u (F_KV as its exact quadratic in u), the result selected: no cosine clamp needed, one
// select instead of four.
float fcomb_f_comb_both_u(float c, FcombLobe lobe) {
  FcombLobe cubics = fcomb_bench_f_comb_cubics(lobe);
  float u = fcomb_lobe_u_from_cosine(c, cubics.shape.x);
  float head = cubics.epicenter.x + u * (cubics.epicenter.y + u * cubics.epicenter.z);
  float tail = fcomb_cubic_lobe(u, cubics.cubic, cubics.shape.y);
  return u <= cubics.shape.z ? head : tail;
}

// The two-cubic select with u taken as n times a saturated t = 1 - c (the clamp before the multiply, as in
// fcomb_schlick) instead of clamping u after it.
float fcomb_f_comb_t(float c, FcombLobe lobe) {
  FcombLobe cubics = fcomb_bench_f_comb_cubics(lobe);
  float t = max(1.0 - c, 0.0);
  float u = cubics.shape.x * t;
  vec4 head = cubics.epicenter;
  vec4 tail = cubics.cubic;
  vec4 k = u <= cubics.shape.z ? head : tail;
  return fcomb_cubic_lobe(u, k, cubics.shape.y);
}

// The library's c q(u) form with both sides' quotients evaluated and the product selected (no coefficient
// select): two Horners instead of three selects.
float fcomb_f_comb_cq_both(float c, FcombLobe lobe) {
  float u = fcomb_lobe_u_from_cosine(c, lobe.shape.x);
  float head = 1.0 - FCOMB_F_KV_SLOPE * u;
  float tail = lobe.cubic.x + u * (lobe.cubic.y + u * lobe.cubic.z);
  float q = u <= lobe.shape.z ? head : tail;
  float f = max(min(c, 1.0) * q, 0.0);
  return u < lobe.shape.y ? f : 0.0;
}

// The minimax F_COMB with both sides' polynomials evaluated and the value selected (one select instead of four):
// the head quadratic 1 + u (a1 + u a2) and the tail cubic. The same roundings as the coefficient select (the
// head's fourth coefficient is 0 and its first 1, so its three-step Horner is this two-step one exactly).
float fcomb_f_comb_minimax_both(float c, FcombLobe lobe) {
  float u = fcomb_lobe_u_from_cosine(c, lobe.shape.x);
  float head = 1.0 + u * (lobe.epicenter.y + u * lobe.epicenter.z);
  float tail = lobe.cubic.x + u * (lobe.cubic.y + u * (lobe.cubic.z + u * lobe.cubic.w));
  float p = u <= lobe.shape.z ? head : tail;
  float f = max(p, 0.0);
  return u < lobe.shape.y ? f : 0.0;
}

// The minimax F_COMB as the library wrote it before issue 14: the two-cubic select over the whole block.
float fcomb_f_comb_minimax_select(float c, FcombLobe lobe) {
  return fcomb_two_cubic_lobe(c, lobe);
}

#endif  // FCOMB_BENCH_F_COMB_FORMS_GLSL
