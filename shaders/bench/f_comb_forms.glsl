#ifndef FCOMB_BENCH_F_COMB_FORMS_GLSL
#define FCOMB_BENCH_F_COMB_FORMS_GLSL
// The ways F_COMB can be written, for the benchmark to compare with the library's coefficient select
// (fcomb_f_comb). Not part of the library: they compute the same function, only slower on SIMD hardware.
#include "fcomb/cubic.glsl"
#include "fcomb/f_kv.glsl"

// As the paper describes it: if in the epicenter, F_KV, else F_KUB2. Lanes on both sides of the junction
// execute both paths. Cost: the cheaper side or both, plus a divergent branch.
float fcomb_f_comb_branch(float c, FcombLobe lobe) {
  c = fcomb_clamp_cosine(c);
  float u = fcomb_lobe_u(c, lobe.shape.x);
  if (u <= lobe.shape.z) {
    return max(0.0, c * (1.0 - FCOMB_F_KV_SLOPE * u));
  }
  return fcomb_cubic_lobe(u, lobe.cubic, lobe.shape.y);
}

// Both sides evaluated, the result selected: no branch, but both polynomials' cost.
float fcomb_f_comb_both(float c, FcombLobe lobe) {
  c = fcomb_clamp_cosine(c);
  float u = fcomb_lobe_u(c, lobe.shape.x);
  float kv = max(0.0, c * (1.0 - FCOMB_F_KV_SLOPE * u));
  float cubic = fcomb_cubic_lobe(u, lobe.cubic, lobe.shape.y);
  return u <= lobe.shape.z ? kv : cubic;
}

// Both sides evaluated in u (F_KV as its exact quadratic in u, FcombLobe.epicenter), the result selected: no
// cosine clamp needed, one select instead of four.
float fcomb_f_comb_both_u(float c, FcombLobe lobe) {
  float u = fcomb_lobe_u_from_cosine(c, lobe.shape.x);
  float head = lobe.epicenter.x + u * (lobe.epicenter.y + u * lobe.epicenter.z);
  float tail = fcomb_cubic_lobe(u, lobe.cubic, lobe.shape.y);
  return u <= lobe.shape.z ? head : tail;
}

// The library's select and Horner with u taken as n times a saturated t = 1 - c (the clamp before the multiply,
// as in fcomb_schlick) instead of clamping u after it.
float fcomb_f_comb_t(float c, FcombLobe lobe) {
  float t = max(1.0 - c, 0.0);
  float u = lobe.shape.x * t;
  vec4 k = u <= lobe.shape.z ? lobe.epicenter : lobe.cubic;
  return fcomb_cubic_lobe(u, k, lobe.shape.y);
}

// A probe of the c q(u) form: both sides as c times a polynomial in u, F_KV = c (1 - 0.786 u) and F_KUB2's cubic
// p(u) = (1 - u / n) (a0 + a1 u + a2 u^2) (its c-form A c^3 + B c^2 + C c has no constant term, so p(n) = 0 and
// the division by 1 - u / n = c is exact). Three selects, a two-step Horner and a multiply by c instead of four
// selects and a three-step Horner. The a_k are derived here from the block by synthetic division; the loop
// hoists that (the block is uniform), so this times the evaluation as if the host had stored the a_k.
float fcomb_f_comb_cq(float c, FcombLobe lobe) {
  float inv_n = 1.0 / lobe.shape.x;
  float a0 = lobe.cubic.x;
  float a1 = lobe.cubic.y + a0 * inv_n;
  float a2 = lobe.cubic.z + a1 * inv_n;
  float u = fcomb_lobe_u_from_cosine(c, lobe.shape.x);
  bool head = u <= lobe.shape.z;
  float q0 = head ? 1.0 : a0;
  float q1 = head ? -FCOMB_F_KV_SLOPE : a1;
  float q2 = head ? 0.0 : a2;
  float q = q0 + u * (q1 + u * q2);
  return u < lobe.shape.y ? max(min(c, 1.0) * q, 0.0) : 0.0;
}

#endif  // FCOMB_BENCH_F_COMB_FORMS_GLSL
