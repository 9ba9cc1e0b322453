#ifndef FCOMB_BENCH_LOBE_FORMS_GLSL
#define FCOMB_BENCH_LOBE_FORMS_GLSL
// Other formulations of F_KUB, F_KUB2, F_COMB, F_KV and the spherical Gaussian than the library's, for the benchmark
// (issue 14 item 2): the same function in exact arithmetic, with n folded into per-material constants so that n and
// the multiply u = n t leave the per-evaluation work, and the cubics expanded in c (the paper's way, unstable). The constants are made from the library's block in the shader;
// the block is uniform in the throughput kernel, so LLVM makes them once per invocation and the timing is of the
// evaluation alone (an engine would make them on the host). Float32 error of each against the double formula:
// tests/lobe_forms_test.cpp. Not part of the library.
#include "fcomb/f_comb.glsl"
#include "fcomb/f_kub.glsl"
#include "fcomb/f_kv.glsl"
#include "fcomb/spherical_gaussian.glsl"

// F_KUB in t = 1 - c: p(u) = b0 + u (b1 + u (b2 + u b3)) with u = n t is b0 + t (n b1 + t (n^2 b2 + t n^3 b3)),
// cut at t_tail = u_tail / n. t = 1 - c is exact for c >= 0.5; no n t rounding. Cost: 1 add, 1 cmp, 1 select
// (t), 3 mad, 1 max, 1 cmp, 1 select, 1 min: one multiply less than the library's.
float fcomb_f_kub_t(float c, FcombLobe lobe) {
  float n = lobe.shape.x;
  vec4 a = lobe.cubic * vec4(1.0, n, n * n, n * n * n);
  float t_tail = lobe.shape.y / n;
  float t = 1.0 - c;
  t = t < 0.0 ? 0.0 : t;  // c > 1: the peak; NaN fails t < t_tail below, so 0
  float p = a.x + t * (a.y + t * (a.z + t * a.w));
  return min(t < t_tail ? max(p, 0.0) : 0.0, 1.0);
}

// The cubic lobe (F_KUB's, F_KUB2's) expanded in c, as the paper writes its cubics: with u = n (1 - c),
// p = d0 + c (d1 + c (d2 + c d3)), d0 = b0 + n b1 + n^2 b2 + n^3 b3, d1 = -(n b1 + 2 n^2 b2 + 3 n^3 b3),
// d2 = n^2 b2 + 3 n^3 b3, d3 = -n^3 b3; cut where c <= 1 - u_tail / n. The d_k grow like n^3 b3 and cancel next to
// c = 1, where the lobe is largest, so float32 loses about log2(n^3 |b3|) bits there (tests/lobe_forms_test.cpp
// measures it): timed to see what the instability would buy. Cost: 1 min, 3 mad, 1 max, 1 cmp, 1 select, 1 min.
float fcomb_cubic_c_form(float c, FcombLobe lobe) {
  float n = lobe.shape.x;
  vec4 b = lobe.cubic;
  float n2 = n * n;
  float n3 = n2 * n;
  float d0 = b.x + b.y * n + b.z * n2 + b.w * n3;
  float d1 = -(b.y * n + 2.0 * b.z * n2 + 3.0 * b.w * n3);
  float d2 = b.z * n2 + 3.0 * b.w * n3;
  float d3 = -b.w * n3;
  float c_tail = 1.0 - lobe.shape.y / n;
  c = min(c, 1.0);  // c > 1: the peak, u = 0; NaN fails c > c_tail below, so 0
  float p = d0 + c * (d1 + c * (d2 + c * d3));
  return min(c > c_tail ? max(p, 0.0) : 0.0, 1.0);
}

// F_COMB's c q(u) in t: q0 + u (q1 + u q2) = q0 + t (n q1 + t n^2 q2), the head's -0.786 u = -0.786 n t; the
// junction and the cut at u_connect / n and u_tail / n. Saves the n t multiply, but the head's slope is no longer a
// constant (-0.786 n is per material): the select picks between two block values there. Cost: 1 add, 1 cmp,
// 1 select (t), 1 cmp + 3 select, 2 mad, 1 min, 1 mul, 1 max, 1 cmp, 1 select.
float fcomb_f_comb_t_folded(float c, FcombLobe lobe) {
  float n = lobe.shape.x;
  float a1 = lobe.cubic.y * n;
  float a2 = lobe.cubic.z * (n * n);
  float k = -FCOMB_F_KV_SLOPE * n;
  float q0_tail = lobe.cubic.x;
  float t_connect = lobe.shape.z / n;
  float t_tail = lobe.shape.y / n;
  float t = 1.0 - c;
  t = t < 0.0 ? 0.0 : t;
  bool epicenter = t <= t_connect;
  float q0 = epicenter ? 1.0 : q0_tail;
  float q1 = epicenter ? k : a1;
  float q2 = epicenter ? 0.0 : a2;
  float f = max(min(c, 1.0) * (q0 + t * (q1 + t * q2)), 0.0);
  return t < t_tail ? f : 0.0;
}

// F_KV as c (1 - k t) with k = 0.786 n folded. Cost: the clamp, 1 add, 1 mad, 1 mul, 1 max.
float fcomb_f_kv_folded(float c, float n) {
  float k = FCOMB_F_KV_SLOPE * n;
  c = fcomb_clamp_cosine(c);
  return max(0.0, c * (1.0 - k * (1.0 - c)));
}

// The spherical Gaussian exp(-n t) as exp2(m t) with m = -n log2(e) folded: exp is exp2 of a product on every
// driver, so this drops one multiply per evaluation. Cost: the clamp, 1 add, 1 mul, exp2, 1 cmp, 1 select.
float fcomb_spherical_gaussian_exp2(float c, float n) {
  float m = -n * 1.4426950408889634;
  c = fcomb_clamp_cosine(c);
  return c > 0.0 ? exp2(m * (1.0 - c)) : 0.0;
}

#endif  // FCOMB_BENCH_LOBE_FORMS_GLSL
