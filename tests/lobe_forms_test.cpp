// Float32 error of the benchmark's formulations of F_KUB, F_KUB2, F_COMB, F_KV and the spherical Gaussian with n
// folded into per-material constants, and of the cubics expanded in c (shaders/bench/lobe_forms.glsl), beside the
// library's forms, against the double formula,
// over n in [1, 10000] and cosines that include the hard ones next to 1 (issue 14 item 2: a formulation counts only
// if it keeps fcomb's 2e-6 float32 target). The per-material constants are made in float, as the shader makes them.
// Compiled with -ffp-contract=off: each line rounds where the GLSL rounds. exp and exp2 are the C library's (close
// to correctly rounded); a driver's own may add its allowed error (Vulkan: 3 + 2|x| ULP) to both forms alike.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "gpu/lobe_params.hpp"
#include "models/f_kv.hpp"
#include "models/model.hpp"

namespace {

constexpr double kTarget = 2e-6;

float clamp_cosine(float c) { return c > 0.0f ? std::fmin(c, 1.0f) : 0.0f; }

// fcomb_f_kub (library): u = n (1 - c), u < 0 -> 0; Horner in u; cut at u_tail; clamp.
float kub_library(float c, const float b[4], float n, float u_tail) {
  float u = n * (1.0f - c);
  u = u < 0.0f ? 0.0f : u;
  const float p = b[0] + u * (b[1] + u * (b[2] + u * b[3]));
  return std::fmin(u < u_tail ? std::fmax(p, 0.0f) : 0.0f, 1.0f);
}
// fcomb_f_kub_t: a_k = n^k b_k and t_tail = u_tail / n made in float; Horner in t.
float kub_t(float c, const float b[4], float n, float u_tail) {
  const float a1 = b[1] * n, a2 = b[2] * (n * n), a3 = b[3] * (n * n * n), t_tail = u_tail / n;
  float t = 1.0f - c;
  t = t < 0.0f ? 0.0f : t;
  const float p = b[0] + t * (a1 + t * (a2 + t * a3));
  return std::fmin(t < t_tail ? std::fmax(p, 0.0f) : 0.0f, 1.0f);
}
// fcomb_cubic_c_form: the cubic expanded in c, d_k made in float from the block; cut at c_tail = 1 - u_tail / n.
float cubic_c_form(float c, const float b[4], float n, float u_tail) {
  const float n2 = n * n, n3 = n2 * n;
  const float d0 = b[0] + b[1] * n + b[2] * n2 + b[3] * n3;
  const float d1 = -(b[1] * n + 2.0f * b[2] * n2 + 3.0f * b[3] * n3);
  const float d2 = b[2] * n2 + 3.0f * b[3] * n3;
  const float d3 = -b[3] * n3;
  const float c_tail = 1.0f - u_tail / n;
  c = std::fmin(c, 1.0f);
  const float p = d0 + c * (d1 + c * (d2 + c * d3));
  return std::fmin(c > c_tail ? std::fmax(p, 0.0f) : 0.0f, 1.0f);
}
// fcomb_f_comb (library) and fcomb_f_comb_t_folded, from the block as the GPU gets it (gpu::lobe_params).
float comb_library(float c, const fcomb::gpu::LobeParams& b) {
  float u = b.shape[0] * (1.0f - c);
  u = u < 0.0f ? 0.0f : u;
  const bool epi = u <= b.shape[2];
  const float q0 = epi ? 1.0f : b.cubic[0], q1 = epi ? -static_cast<float>(fcomb::kFkvSlope) : b.cubic[1],
              q2 = epi ? 0.0f : b.cubic[2];
  const float f = std::fmax(std::fmin(c, 1.0f) * (q0 + u * (q1 + u * q2)), 0.0f);
  return u < b.shape[1] ? f : 0.0f;
}
float comb_t_folded(float c, const fcomb::gpu::LobeParams& b) {
  const float n = b.shape[0], a1 = b.cubic[1] * n, a2 = b.cubic[2] * (n * n);
  const float k = -static_cast<float>(fcomb::kFkvSlope) * n, t_connect = b.shape[2] / n, t_tail = b.shape[1] / n;
  float t = 1.0f - c;
  t = t < 0.0f ? 0.0f : t;
  const bool epi = t <= t_connect;
  const float q0 = epi ? 1.0f : b.cubic[0], q1 = epi ? k : a1, q2 = epi ? 0.0f : a2;
  const float f = std::fmax(std::fmin(c, 1.0f) * (q0 + t * (q1 + t * q2)), 0.0f);
  return t < t_tail ? f : 0.0f;
}
float kv_library(float c, float n) {
  c = clamp_cosine(c);
  return std::fmax(0.0f, c * (1.0f - static_cast<float>(fcomb::kFkvSlope) * (n * (1.0f - c))));
}
float kv_folded(float c, float n) {
  const float k = static_cast<float>(fcomb::kFkvSlope) * n;
  c = clamp_cosine(c);
  return std::fmax(0.0f, c * (1.0f - k * (1.0f - c)));
}
float sg_library(float c, float n) {
  c = clamp_cosine(c);
  return c > 0.0f ? std::exp(-(n * (1.0f - c))) : 0.0f;
}
float sg_exp2(float c, float n) {
  const float m = -n * 1.4426950408889634f;
  c = clamp_cosine(c);
  return c > 0.0f ? std::exp2(m * (1.0f - c)) : 0.0f;
}

std::vector<float> cosines() {
  std::vector<float> c;
  for (int i = 0; i <= 4096; ++i) c.push_back(static_cast<float>(i) / 4096.0f);
  for (int k = 1; k <= 4096; k *= 2) c.push_back(1.0f - static_cast<float>(k) * 0x1p-24f);
  for (int j = 0; j <= 2000; ++j) c.push_back(static_cast<float>(1.0 - std::pow(10.0, -7.0 + 6.0 * j / 2000.0)));
  return c;
}

std::vector<float> shininesses() {
  std::vector<float> n;
  for (int i = 0; i <= 400; ++i) n.push_back(static_cast<float>(std::pow(10000.0, i / 400.0)));
  for (float k : {1.0f, 2.0f, 80.0f, 256.0f, 1000.0f, 10000.0f}) n.push_back(k);
  return n;
}

struct Errors {
  double library = 0.0, folded = 0.0;
  double c_form = 0.0;          // the cubics only: fcomb_cubic_c_form
  double c_form_small_n = 0.0;  // the same for n <= 16
};

// Near the tail cut either side is right when the float u (or t) and the double one straddle u_tail: those
// cosines are skipped (the conformance harness accepts both values there).
Errors cubic_errors(fcomb::Model model) {
  Errors e;
  for (float n : shininesses()) {
    const fcomb::ModelInstance ref(model, n);
    const auto* k = ref.cubic();
    const float b[4] = {static_cast<float>(k->b[0]), static_cast<float>(k->b[1]), static_cast<float>(k->b[2]),
                        static_cast<float>(k->b[3])};
    const float u_tail = static_cast<float>(k->u_tail);
    for (float c : cosines()) {
      const double u = n * (1.0 - static_cast<double>(c));
      if (std::fabs(u - k->u_tail) <= 1e-5 * k->u_tail) continue;
      const double exact = ref(c);
      e.library = std::max(e.library, std::fabs(kub_library(c, b, n, u_tail) - exact));
      e.folded = std::max(e.folded, std::fabs(kub_t(c, b, n, u_tail) - exact));
      const double c_err = std::fabs(cubic_c_form(c, b, n, u_tail) - exact);
      e.c_form = std::max(e.c_form, c_err);
      if (n <= 16.0f) e.c_form_small_n = std::max(e.c_form_small_n, c_err);
    }
  }
  return e;
}

// Near the junction and the cut either side is right (as above).
Errors comb_errors() {
  Errors e;
  for (float n : shininesses()) {
    const fcomb::ModelInstance ref(fcomb::Model::f_comb, n);
    const fcomb::gpu::LobeParams b = fcomb::gpu::lobe_params(ref);
    const fcomb::LobeShape& s = *ref.shape();
    for (float c : cosines()) {
      const double u = n * (1.0 - static_cast<double>(c));
      if (std::fabs(u - s.u_tail) <= 1e-5 * s.u_tail || std::fabs(u - s.u_junction) <= 1e-5 * s.u_junction) continue;
      const double exact = ref(c);
      e.library = std::max(e.library, std::fabs(comb_library(c, b) - exact));
      e.folded = std::max(e.folded, std::fabs(comb_t_folded(c, b) - exact));
    }
  }
  return e;
}

template <typename Lib, typename Folded>
Errors closed_form_errors(fcomb::Model m, Lib lib, Folded folded) {
  Errors e;
  for (float n : shininesses()) {
    const fcomb::ModelInstance ref(m, n);
    for (float c : cosines()) {
      const double exact = ref(c);
      e.library = std::max(e.library, std::fabs(lib(c, n) - exact));
      e.folded = std::max(e.folded, std::fabs(folded(c, n) - exact));
    }
  }
  return e;
}

TEST(LobeForms, FkubTFormKeepsTheTarget) {
  const Errors e = cubic_errors(fcomb::Model::f_kub);
  std::printf("F_KUB library (u): %.3g, t form with n folded: %.3g\n", e.library, e.folded);
  EXPECT_LE(e.library, kTarget);
  EXPECT_LE(e.folded, kTarget);
}

TEST(LobeForms, Fkub2TFormKeepsTheTarget) {
  const Errors e = cubic_errors(fcomb::Model::f_kub2);
  std::printf("F_KUB2 library (u): %.3g, t form with n folded: %.3g\n", e.library, e.folded);
  EXPECT_LE(e.library, kTarget);
  EXPECT_LE(e.folded, kTarget);
}

// The c form (the paper's way of writing its cubics) cancels next to c = 1: the bench times it as a probe, and
// this is why it is one. Its error grows with n; it misses the target even for n <= 16, by less there.
TEST(LobeForms, CubicCFormLosesTheTargetAtLargeN) {
  for (fcomb::Model m : {fcomb::Model::f_kub, fcomb::Model::f_kub2}) {
    const Errors e = cubic_errors(m);
    std::printf("%s c form: %.3g over n in [1, 10000], %.3g for n <= 16\n", fcomb::to_string(m).data(), e.c_form,
                e.c_form_small_n);
    EXPECT_GT(e.c_form, 1e3 * kTarget);
    EXPECT_LT(e.c_form_small_n, 1e2 * kTarget);
    EXPECT_GT(e.c_form_small_n, kTarget);
  }
}

TEST(LobeForms, FcombTFoldedKeepsTheTarget) {
  const Errors e = comb_errors();
  std::printf("F_COMB library c q(u): %.3g, in t with n folded: %.3g\n", e.library, e.folded);
  EXPECT_LE(e.library, kTarget);
  EXPECT_LE(e.folded, kTarget);
}

TEST(LobeForms, FkvFoldedKeepsTheTarget) {
  const Errors e = closed_form_errors(fcomb::Model::f_kv, kv_library, kv_folded);
  std::printf("F_KV library: %.3g, 0.786 n folded: %.3g\n", e.library, e.folded);
  EXPECT_LE(e.library, kTarget);
  EXPECT_LE(e.folded, kTarget);
}

// exp2(m t) rounds m = -n log2(e) once more than exp(-n t) rounds n t, and that relative error d becomes a
// relative error |m t| d of the result, largest where exp(-u) u is (u = 1): the same order as the library's.
TEST(LobeForms, SphericalGaussianExp2KeepsTheTarget) {
  const Errors e = closed_form_errors(fcomb::Model::spherical_gaussian, sg_library, sg_exp2);
  std::printf("spherical Gaussian exp(-n t): %.3g, exp2(m t): %.3g\n", e.library, e.folded);
  EXPECT_LE(e.library, kTarget);
  EXPECT_LE(e.folded, kTarget);
}

}  // namespace
