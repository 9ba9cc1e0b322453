#ifndef FCOMB_PAPER_FITS_GLSL
#define FCOMB_PAPER_FITS_GLSL
#include "f_kv.glsl"

// F_COMB with its coefficients computed in the shader from n, for shininess that varies per pixel (e.g. from a
// texture): the paper's power-of-two fits of A2, B2, C2 (sec. 3, B2 piecewise at n = 32) and its simplified
// connect(n) polynomial. Valid for n in [5, 256]; n is clamped into that range (a shader cannot report an
// error). The fits are 2.6e-2 from the exact lobe and the junction up to 1.1 deg off (README).
//
// Stable evaluation: the cubic is written in t = 1 - c as s0 + t (P1 + t (P2 + t P3)) with s0 = A2 + B2 + C2,
// P1 = -(3 A2 + 2 B2 + C2), P2 = 3 A2 + B2, P3 = -A2. Each is a polynomial in n whose coefficients are exact sums
// of powers of two spanning fewer than 24 bits, so every combination is exact in float32 (folded or not) and
// the n^2 terms that cancel in A2 + B2 + C2 cancel exactly.
// Error vs the double formula: <= 2e-6 absolute (measured by `fcomb conform`). Cost: ~14 mad for the
// coefficients, 1 sqrt + 1 div (tail: first minimum of the cubic), 4 mad (junction), then the cosine clamp and a
// two-cubic select in t (1 add, 1 cmp, 4 select, 3 mad, 1 clamp, 1 cmp, 1 select).

// A2 = a2 n^2 + a1 n + a0; B2 = b3 n^3 + b2 n^2 + b1 n + b0 (two pieces); C2 = c2 n^2 + c1 n + c0.
const float FCOMB_FIT_A2_2 = 1.0 / 16.0 + 1.0 / 64.0 + 1.0 / 1024.0 + 1.0 / 2048.0 + 1.0 / 65536.0;
const float FCOMB_FIT_A2_1 = 1.0 / 8.0 + 1.0 / 16.0 + 1.0 / 128.0 + 1.0 / 256.0;
const float FCOMB_FIT_A2_0 = 1.0 / 128.0 + 1.0 / 256.0 - 1.0 / 2048.0;
const float FCOMB_FIT_C2_2 = 1.0 / 16.0 + 1.0 / 64.0 + 1.0 / 1024.0 + 1.0 / 2048.0;
const float FCOMB_FIT_C2_1 = -(1.0 / 4.0 + 1.0 / 16.0 - 1.0 / 1024.0 - 1.0 / 2048.0);
const float FCOMB_FIT_C2_0 = 1.0 / 8.0 + 1.0 / 16.0 - 1.0 / 128.0 - 1.0 / 512.0;
// n < 32
const float FCOMB_FIT_B2L_3 = -(1.0 / 65536.0 - 1.0 / 1048576.0);
const float FCOMB_FIT_B2L_2 = -(1.0 / 8.0 + 1.0 / 32.0 + 1.0 / 512.0 + 1.0 / 16384.0);
const float FCOMB_FIT_B2L_1 = 1.0 / 8.0 - 1.0 / 32.0 - 1.0 / 512.0;
const float FCOMB_FIT_B2L_0 = 1.0 / 2.0 + 3.0 / 8.0 - 1.0 / 32.0 - 1.0 / 512.0;
// n >= 32
const float FCOMB_FIT_B2H_2 = -(1.0 / 8.0 + 1.0 / 32.0 + 1.0 / 512.0 + 1.0 / 1024.0 + 1.0 / 65536.0);
const float FCOMB_FIT_B2H_1 = 1.0 / 8.0 - 1.0 / 128.0 - 1.0 / 256.0 - 1.0 / 1024.0 - 1.0 / 2048.0;
const float FCOMB_FIT_B2H_0 = 1.0 / 2.0 + 1.0 / 8.0 + 1.0 / 32.0 - 1.0 / 512.0;

// The t-form coefficients (s0, P1, P2, P3) of the fitted F_KUB2 at n in [5, 256]; only the evaluation in n rounds.
// Cost: 1 cmp, 4 select, 11 mad.
vec4 fcomb_fit_kub2_t_coefficients(float n) {
  bool low = n < 32.0;
  // B2 = b3 n^3 + b2 n^2 + b1 n + b0, piecewise.
  float b3 = low ? FCOMB_FIT_B2L_3 : 0.0;
  float b2 = low ? FCOMB_FIT_B2L_2 : FCOMB_FIT_B2H_2;
  float b1 = low ? FCOMB_FIT_B2L_1 : FCOMB_FIT_B2H_1;
  float b0 = low ? FCOMB_FIT_B2L_0 : FCOMB_FIT_B2H_0;
  // s0 = A2 + B2 + C2, P1 = -(3 A2 + 2 B2 + C2), P2 = 3 A2 + B2, P3 = -A2, each per power of n.
  float s0 = ((b3 * n + (FCOMB_FIT_A2_2 + b2 + FCOMB_FIT_C2_2)) * n + (FCOMB_FIT_A2_1 + b1 + FCOMB_FIT_C2_1)) * n +
             (FCOMB_FIT_A2_0 + b0 + FCOMB_FIT_C2_0);
  float p1 = ((-2.0 * b3 * n - (3.0 * FCOMB_FIT_A2_2 + 2.0 * b2 + FCOMB_FIT_C2_2)) * n -
              (3.0 * FCOMB_FIT_A2_1 + 2.0 * b1 + FCOMB_FIT_C2_1)) * n -
             (3.0 * FCOMB_FIT_A2_0 + 2.0 * b0 + FCOMB_FIT_C2_0);
  float p2 = ((b3 * n + (3.0 * FCOMB_FIT_A2_2 + b2)) * n + (3.0 * FCOMB_FIT_A2_1 + b1)) * n + (3.0 * FCOMB_FIT_A2_0 + b0);
  float p3 = -((FCOMB_FIT_A2_2 * n + FCOMB_FIT_A2_1) * n + FCOMB_FIT_A2_0);
  return vec4(s0, p1, p2, p3);
}

// The paper's simplified connect(n) in radians (three pieces). Cost: 2 cmp, 6 select, 2 mad.
float fcomb_fit_connect_angle(float n) {
  bool low = n < 32.0, mid = n < 100.0;
  float k2 = low ? 1.0 / 4096.0 + 1.0 / 262144.0 : (mid ? 1.0 / 65536.0 - 1.0 / 1048576.0 - 1.0 / 2097152.0 : 1.0 / 1048576.0);
  float k1 = low ? -1.0 / 64.0 : (mid ? -(1.0 / 128.0 - 1.0 / 256.0 - 1.0 / 1024.0 + 1.0 / 32768.0)
                                      : -(1.0 / 2048.0 + 1.0 / 16384.0 + 1.0 / 32768.0));
  float k0 = low ? 1.0 / 2.0 - 1.0 / 16.0 - 1.0 / 64.0 - 1.0 / 128.0 - 1.0 / 512.0
                 : (mid ? 1.0 / 4.0 + 1.0 / 128.0 + 1.0 / 1024.0 : 1.0 / 8.0 + 1.0 / 64.0 + 1.0 / 128.0);
  return (k2 * n + k1) * n + k0;
}

// F_COMB from n alone. Domain: any c (clamped), n clamped to [5, 256].
float fcomb_f_comb_fit(float c, float n) {
  n = clamp(n, 5.0, 256.0);
  c = fcomb_clamp_cosine(c);
  float t = 1.0 - c;
  vec4 k = fcomb_fit_kub2_t_coefficients(n);
  // Tail: first minimum of p(t) = s0 + P1 t + P2 t^2 + P3 t^3, i.e. the smaller root of P1 + 2 P2 t + 3 P3 t^2,
  // in the cancellation-free form -P1 / (P2 + sqrt(P2^2 - 3 P1 P3)); no minimum (negative discriminant): none.
  float disc = k.z * k.z - 3.0 * k.y * k.w;
  float t_tail = disc >= 0.0 ? -k.y / (k.z + sqrt(max(disc, 0.0))) : 1.0;
  // 1 - cos(theta) = theta^2/2 (1 - theta^2/12 (1 - theta^2/30)), exact to 3e-9 relative for theta <= 0.35 (the
  // largest connect angle, at n = 5): no transcendental, and no Vulkan sin() error (2^-11 absolute) on the junction.
  float theta = fcomb_fit_connect_angle(n), th2 = theta * theta;
  float t_connect = 0.5 * th2 * (1.0 - th2 / 12.0 * (1.0 - th2 / 30.0));
  // F_KV in t: (1 - t)(1 - 0.786 n t) = 1 - (1 + 0.786 n) t + 0.786 n t^2.
  float kv = FCOMB_F_KV_SLOPE * n;
  vec4 q = t <= t_connect ? vec4(1.0, -(1.0 + kv), kv, 0.0) : k;
  float p = q.x + t * (q.y + t * (q.z + t * q.w));
  return t < t_tail ? clamp(p, 0.0, 1.0) : 0.0;
}

#endif  // FCOMB_PAPER_FITS_GLSL
