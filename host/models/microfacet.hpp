// The glTF metallic-roughness material with an fcomb lobe as its distribution term: the double-precision reference of
// shaders/include/fcomb/microfacet.glsl (same names without the fcomb_ prefix) and of the renderer's glTF shading
// mode (shaders/render/shade_common.glsl, shade_lights_gltf).
//   f(l, v) = (1 - F) (1 - metallic) base / pi + F D V,  F0 = mix(0.04, base, metallic)   (glTF 2.0, Appendix B)
//   D = (n + 2) / (2 pi) F_model(N.H)         the lobe normalised as Blinn-Phong's c^n is (Blinn 1977)
//   F = F0 + (1 - F0) (1 - V.H)^5             Schlick 1994
//   V = G1(N.L) G1(N.V) / (4 N.L N.V)         Smith's G1 for Beckmann by Walter's rational fit (Walter et al.
//                                             2007, eq. 27), alpha^2 = 2 / (n + 2) (ibid., eq. 33)
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fcomb::microfacet {

inline constexpr double kDielectricF0 = 0.04;

inline double lobe_normalization(double n) { return (n + 2.0) / (2.0 * std::numbers::pi); }

inline double fresnel_schlick(double f0, double v_dot_h) {
  const double m = 1.0 - std::clamp(v_dot_h, 0.0, 1.0);
  return f0 + (1.0 - f0) * m * m * m * m * m;
}

// Schlick's rational G1 = x / (x (1 - k) + k), k = alpha sqrt(2 / pi) (Schlick 1994): kept to measure against,
// not used by the shading.
inline double g1_schlick(double n_dot_x, double n) {
  const double k = std::sqrt(4.0 / (std::numbers::pi * (n + 2.0)));
  return n_dot_x / (n_dot_x * (1.0 - k) + k);
}

// Smith's exact G1 for Beckmann (Walter et al. 2007, eq. 25): a = 1 / (alpha tan(theta)),
// Lambda = (erf(a) - 1) / 2 + exp(-a^2) / (2 a sqrt(pi)), G1 = 1 / (1 + Lambda).
inline double g1_smith_beckmann_exact(double n_dot_x, double n) {
  if (n_dot_x >= 1.0) return 1.0;
  if (n_dot_x <= 0.0) return 0.0;
  const double alpha = std::sqrt(2.0 / (n + 2.0));
  const double a = n_dot_x / (alpha * std::sqrt(1.0 - n_dot_x * n_dot_x));
  const double lambda = 0.5 * (std::erf(a) - 1.0) + std::exp(-a * a) / (2.0 * a * std::sqrt(std::numbers::pi));
  return 1.0 / (1.0 + lambda);
}

// Walter's rational fit of it (eq. 27), as the shader computes it (clamped to [1e-4, 1]).
inline double smith_g1_beckmann(double n_dot_x, double n) {
  const double x = std::clamp(n_dot_x, 1e-4, 1.0);
  const double a = x / std::sqrt(std::max(1.0 - x * x, 1e-12)) * std::sqrt(0.5 * n + 1.0);
  if (a >= 1.6) return 1.0;
  return (3.535 * a + 2.181 * a * a) / (1.0 + 2.276 * a + 2.577 * a * a);
}

// V = G1(N.L) G1(N.V) / (4 N.L N.V), the cosines clamped to at least 1e-4 as the shader does.
inline double visibility_beckmann(double n_dot_l, double n_dot_v, double n) {
  const double l = std::max(n_dot_l, 1e-4);
  const double v = std::max(n_dot_v, 1e-4);
  return smith_g1_beckmann(l, n) * smith_g1_beckmann(v, n) / (4.0 * l * v);
}

// The specular term F D V for one colour channel, the lobe given as lobe(N.H) (c^n for exact Blinn-Phong).
template <class Lobe>
double specular(const Lobe& lobe, double n, double f0, double n_dot_l, double n_dot_v, double n_dot_h, double v_dot_h) {
  return fresnel_schlick(f0, v_dot_h) * lobe_normalization(n) * lobe(n_dot_h) *
         visibility_beckmann(n_dot_l, n_dot_v, n);
}

}  // namespace fcomb::microfacet
