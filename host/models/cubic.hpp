// The cubic lobe shared by F_KUB and F_KUB2: p(c) = A c^3 + B c^2 + C c (the paper's form, D = 0), its stable
// form in u = n (1 - c), and the tail rule that keeps it inside [0, 1].
#pragma once

#include <array>

namespace fcomb {

// Coefficients of one cubic lobe at one shininess, in both forms and with the tail point.
//
// Stable form: p = b0 + u (b1 + u (b2 + u b3)), u = n (1 - c). The c-form coefficients reach ~4e5 at n = 1000 and
// cancel to ~1 near c = 1 (float32 Horner in c loses ~1e-2 there); the b_k stay O(1) for every n, and u is small
// where the lobe is large, so this form keeps float32 near its rounding error. The host converts in double.
//
// Tail rule (the paper does not say how it limits the cubics): the cubic is used for u < u_tail and is 0
// from there on, where u_tail is the first critical point of p(u) after the peak (its first local minimum), or
// its first zero if that comes earlier (only for 2 < n < 3), or n (c = 0) when p has neither in (0, n). Justification:
// c^n is monotone in c, so past its first minimum the cubic no longer resembles the lobe (it rises again by orders of
// magnitude: F_KUB exceeds 1000 near c = 0.5 at n = 256); among cut points on the monotone branch the minimum gives the
// smallest jump to 0, p(u_tail) <= G. Measured over n in [1, 10000]: the jump reaches G where the minimum falls on the
// L node (n ~ 7 for F_KUB: 1/18; n ~ 11 for F_KUB2: 1/32) and shrinks with n for F_KUB (0.013 at n = 80, 0.005 at
// 1000); F_KUB2 stays near 0.026. Results are clamped to [0, 1] (F_KUB2 reaches A2 + B2 + C2 ~ 0.84 at c = 1 and may
// overshoot 1 only at n ~ 1).
struct CubicCoefficients {
  double n = 0.0;
  double A = 0.0, B = 0.0, C = 0.0;  // paper form, in c
  std::array<double, 4> b{};         // stable form, in u
  double u_tail = 0.0;

  // The paper form's coefficients -> both forms and the tail. Requires n >= 1.
  static CubicCoefficients from_paper_form(double n, double A, double B, double C);
  // The cubic through four (u_i, value_i) nodes, solved in double by Newton divided differences in u (well
  // conditioned: the nodes are O(1) apart in u, while in c they crowd within ~1/n of 1).
  static CubicCoefficients through_nodes(double n, const std::array<double, 4>& u, const std::array<double, 4>& value);
};

// p in the paper's c-form, unclamped (for tests and the paper's own figures).
double cubic_paper_form(const CubicCoefficients& k, double c);
// p in the stable u-form, unclamped.
double cubic_u_form(const CubicCoefficients& k, double u);
// The lobe model: c clamped to [0, 1], 0 from the tail on, result clamped to [0, 1].
double cubic_lobe(const CubicCoefficients& k, double c);

}  // namespace fcomb
