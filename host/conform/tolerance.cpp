#include "conform/tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "gpu/lobe_params.hpp"
#include "models/blinn_phong.hpp"
#include "models/cook_torrance.hpp"
#include "models/low_abc.hpp"
#include "models/f_comb_minimax_pp.hpp"
#include "models/f_kub2.hpp"
#include "models/f_kv.hpp"
#include "models/fast_pow.hpp"
#include "models/lobe_shape.hpp"
#include "models/lobe_variable.hpp"

namespace fcomb::conform {
namespace {

// Results this small may be flushed to zero (or be denormals): accepted as 0 within this floor.
double underflow_floor(Precision p) { return p == Precision::fp32 ? 0x1p-126 : 0x1p-14; }

struct Poly {
  std::array<double, 4> b;
};

// Rounding bound of p(u) = b0 + u (b1 + u (b2 + u b3)) evaluated in precision p at a u that carries 2 ULP:
// Horner's 3 mul + 3 add cost at most 6 ULP of the terms' magnitude S = sum |b_k| u^k (Higham, "Accuracy and
// Stability of Numerical Algorithms", 5.1), storing each b_k rounds half an ULP of its term, and the error in u
// moves p by |p'(u)| 2 ULP u. `coefficient_terms` adds what computing the coefficients on the GPU costs.
double cubic_bound(const std::array<double, 4>& b, double u, double U, double coefficient_terms) {
  double s = 0.0, uk = 1.0;
  for (double bk : b) {
    s += std::abs(bk) * uk;
    uk *= u;
  }
  const double dp = std::abs(b[1] + u * (2.0 * b[2] + 3.0 * u * b[3]));
  return U * (6.5 * s + 2.0 * u * dp + coefficient_terms);
}

// Rounding bound of c q(u), q = q0 + u (q1 + u q2), the c-factored form of a shape's piece p(u) = (1 - u/n) q(u)
// + r u^3 (fcomb_f_comb): q's Horner (2 mul + 2 add, 4 ULP of S = sum |q_k| u^k) and the q_k's storage (half an
// ULP of S), u's 2 ULP through q', the product by c and, in float16, c = 1 - t (1 ULP of the result each), and
// the remainder r u^3 the division leaves (0 to rounding, Cubic.FcombSidesAreCTimesAQuadratic).
double c_factored_bound(const std::array<double, 4>& p, double n, double c, double u, double U) {
  const CQuotient d = c_quotient(p, n);
  const double s = std::abs(d.q[0]) + u * (std::abs(d.q[1]) + u * std::abs(d.q[2]));
  const double dq = std::abs(d.q[1] + 2.0 * u * d.q[2]);
  const double value = std::abs(c * (d.q[0] + u * (d.q[1] + u * d.q[2])));
  return U * (c * (4.5 * s + 2.0 * u * dq) + 2.0 * value) + std::abs(d.remainder) * u * u * u;
}

// The in-shader fits: each t-form coefficient is a cubic in n evaluated by Horner (6 ULP of sum |coef_j| n^j).
double fit_coefficient_terms(double n, double t) {
  const auto f = f_kub2_fit_polynomials(n);
  double total = 0.0, tk = 1.0;
  for (int k = 0; k < 4; ++k) {
    // t-form coefficient k as combinations of A2, B2, C2: s0 = A+B+C, P1 = -(3A+2B+C), P2 = 3A+B, P3 = -A.
    static constexpr double wa[4] = {1, 3, 3, 1}, wb[4] = {1, 2, 1, 0}, wc[4] = {1, 1, 0, 0};
    double m = 0.0, nj = 1.0;
    for (int j = 0; j < 4; ++j) {
      m += std::abs(wa[k] * f.A2[j] + wb[k] * f.B2[j] + wc[k] * f.C2[j]) * nj;
      nj *= n;
    }
    total += 6.0 * m * tk;
    tk *= t;
  }
  return total;
}

// The per-pixel minimax F_COMB (fcomb_f_comb_minimax_from_n): each lobe coefficient k (head: 1, a1, a2; tail:
// b0..b3) is C0 + x (C1 + x C2), x = 1/n. x carries 2.5 ULP (the division), which moves the coefficient by
// 2.5 ULP |C1 x + 2 C2 x^2|; the Horner's 2 mul + 2 add (fused or not) at most 4 ULP of |C0| + |C1| x + |C2| x^2.
// A coefficient's error is multiplied by u^k in the lobe, so the sum is over u^k, in ULP.
double minimax_pp_coefficient_terms(double n, double u, bool head) {
  n = std::clamp(n, kMinimaxPpMinN, kMinimaxPpMaxN);
  const auto& s = n < kMinimaxPpSplit ? minimax_pp::kLow : minimax_pp::kHigh;
  const double x = 1.0 / n;
  double total = 0.0, uk = head ? u : 1.0;  // the head's constant 1 is exact
  const int first = head ? 0 : 0, count = head ? 2 : 4;
  for (int k = first; k < count; ++k) {
    const auto& c = head ? s.head : s.tail;
    const double c0 = c[0][k], c1 = c[1][k], c2 = c[2][k];
    total += uk * (4.0 * (std::abs(c0) + std::abs(c1) * x + std::abs(c2) * x * x) +
                   2.5 * std::abs(c1 * x + 2.0 * c2 * x * x));
    uk *= u;
  }
  return total;
}

// fcomb_fast_pow against its double formula (the same float32 cubics): the split of c and x = m - 1 are exact;
// log2's Horner (3 mul + 3 add) and x p costs 7 ULP of its terms S, adding e 1 ULP of L; n (rounded to float,
// half an ULP) times L 1 ULP of y. An error d in y moves q(f) by q'/q d <= 0.75 d relative (ln2 = 0.69 for the
// exact 2^f). floor(y) and f = y - floor(y) are exact, and where the GPU's y and the reference's fall on either
// side of an integer, q(1) = 2 q(0) to the constants' rounding (1 ULP). q's Horner: 6 ULP of 1 + sum |q_k| f^k.
double fast_pow_bound(double c, double n, double U, double value) {
  if (c <= 0.0) return 0.0;
  using namespace fast_pow_constants;
  const FastPowSplit split = fast_pow_split(c);
  const double L = split.e + fast_pow_x_p(split.x), ax = std::abs(split.x);
  const double S =
      ax * (std::abs(kLog2P[0]) + ax * (std::abs(kLog2P[1]) + ax * (std::abs(kLog2P[2]) + ax * std::abs(kLog2P[3]))));
  const double dL = U * (7.0 * S + std::abs(L));
  const double y = std::max(n * L, -127.0);
  const double dy = n * dL + 1.5 * U * std::abs(y);
  const double f = y - std::floor(y);
  const double Sq = 1.0 + f * (std::abs(kExp2Q[0]) + f * (std::abs(kExp2Q[1]) + f * std::abs(kExp2Q[2])));
  return value * (0.75 * dy + U * (6.0 * Sq + 1.0));
}

// The tolerance of the reference at cosine c (already clamped to [0, 1]) with value `value`.
double tolerance_at(const Variant& v, const ModelInstance& ref, double c, double value) {
  const double U = ulp(v.precision), n = ref.n(), u = lobe_u(c, n);
  const double floor = underflow_floor(v.precision);
  if (const LobeShape* s = ref.shape()) {
    // Every host-coefficient lobe: the cubic that applies at u, plus, for the in-shader fits, what computing its
    // coefficients from n costs (the head's F_KV coefficients: 1 + 0.786 n t, 2 ULP each).
    const bool head = s->has_head() && u <= s->u_junction;
    if (s->c_factored && !v.paper_fit_in_shader && !v.minimax_pp_in_shader) {
      return c_factored_bound(s->piece_at(u), n, c, u, U) + floor;
    }
    const double extra = v.minimax_pp_in_shader   ? minimax_pp_coefficient_terms(n, u, head)
                         : !v.paper_fit_in_shader ? 0.0
                         : head                   ? 6.0 * (1.0 + kFkvSlope * n * (u / n) * 2.0)
                                                  : fit_coefficient_terms(n, u / n);
    return cubic_bound(s->piece_at(u), u, U, extra) + floor;
  }
  switch (*v.reference) {
    case Model::blinn_phong:
    case Model::phong: {
      if (c <= 0.0) return floor;
      // pow(c, n) = exp2(n log2 c): log2 c carries 2^-21 absolute on [0.5, 2), else 3 ULP; the product 1 ULP;
      // exp2 (3 + 2|z|) ULP; an absolute error d in z is a relative error ln2 d in the result.
      const double lg = std::log2(c), z = n * lg;
      const double log_err = (c >= 0.5) ? 0x1p-21 : 3.0 * U * std::abs(lg);
      const double z_err = n * log_err + U * std::abs(z);
      return (std::log(2.0) * z_err + U * (3.0 + 2.0 * std::abs(z))) * value + floor;
    }
    case Model::schlick:
      // In t = 1 - c (fcomb/schlick.glsl): t and 1 - t (1 ULP each), n t (1), the sum (1), the division (2.5), and
      // t's rounding seen through n t (1): 7.5 ULP of the result. Below c = 0.5, 1 - t moves c by up to 2^-25
      // absolute: value / c times that, value / c = 1 / (n t + c) <= 1.
      return 7.5 * U * value + (c < 0.5 && c > 0.0 ? 0x1p-25 * value / c : 0.0) + floor;
    case Model::spherical_gaussian:
      // exp(-u): (3 + 2u) ULP, plus u's 2 ULP as a relative error 2 ULP u of the result.
      return U * (3.0 + 4.0 * u) * value + floor;
    case Model::f_kv: {
      // c (1 - k u): k u 3.5 ULP (k = 0.786 rounded, u 2, product 1), 1 - k u and c (...) 1 each, and for
      // float16 c = 1 - t one more.
      const double ku = kFkvSlope * u;
      return U * c * (3.5 * ku + 3.0 * std::abs(1.0 - ku)) + floor;
    }
    case Model::fast_pow: return fast_pow_bound(c, n, U, value) + floor;
    case Model::f_kub:
    case Model::f_kub2:
    case Model::f_comb:
    case Model::f_comb_minimax: break;  // shaped: above
  }
  return floor;
}

// A branch of the reference's piecewise definition: where it switches (in u), how much relative rounding that
// threshold carries on the GPU (host-computed: stored in the precision, half an ULP; in-shader fits: computed
// through sqrt and a division, 32 ULP by the same op counting), and which switch it is.
struct Branch {
  double u_threshold;
  double rel;
  enum class Kind { junction, tail } kind;
};

// The value of the other side of a branch at c: below the threshold the reference uses the head (junction) or
// the tail cubic (tail), so the other side is the tail cubic or the cut's 0, and vice versa.
double other_side(const LobeShape& s, Branch::Kind kind, double c, bool below) {
  const double u = lobe_u(c, s.n);
  const auto clamped = [u](const std::array<double, 4>& p) { return std::clamp(lobe_polynomial(p, u), 0.0, 1.0); };
  if (kind == Branch::Kind::junction) return below ? clamped(s.tail) : clamped(s.head);
  return below ? 0.0 : clamped(s.tail);
}

std::vector<Branch> branches(const Variant& v, const LobeShape& s) {
  const double U = ulp(v.precision);
  // The per-pixel minimax junction: computed as a quadratic in x (as its coefficients above, < 8 ULP relative at
  // u_junction >= 0.4); 16 ULP with margin. Its cut u_tail = n is exact.
  const double rel = v.paper_fit_in_shader ? 32.0 * U : v.minimax_pp_in_shader ? 16.0 * U : 0.5 * U;
  std::vector<Branch> out;
  if (s.has_head()) out.push_back({s.u_junction, rel, Branch::Kind::junction});
  out.push_back({s.u_tail, rel, Branch::Kind::tail});
  return out;
}

// F_PIECES: the tolerance of piece i's value at s (its t = s - i), clamped as the shader does.
Expected piece_expected(const CubicPieces& p, int i, double s) {
  const double U = ulp(Precision::fp32), t = s - i;
  const auto& a = p.t_coeff[static_cast<std::size_t>(i)];
  double sum = 0.0, tk = 1.0;
  for (double aj : a) {
    sum += std::abs(aj) * tk;
    tk *= std::abs(t);
  }
  const double dp = std::abs(a[1] + t * (2.0 * a[2] + 3.0 * t * a[3]));
  const double value = std::clamp(cubic_piece(p, i, t), 0.0, 1.0);
  return {value, U * (6.5 * sum + 3.5 * s * dp) + underflow_floor(Precision::fp32)};
}

}  // namespace

std::vector<Expected> expected_pieces_values(const CubicPieces& p, float x) {
  std::vector<Expected> out;
  const double U = ulp(Precision::fp32), floor = underflow_floor(Precision::fp32);
  auto add = [&](double c) {
    const double u = lobe_u(clamp_cosine(c), p.n), s = u * p.k / p.u_tail;
    if (!(u < p.u_tail)) {
      out.push_back({0.0, floor});
    } else {
      out.push_back(piece_expected(p, std::clamp(static_cast<int>(s), 0, p.k - 1), s));
    }
  };
  const double c = clamp_cosine(x);
  add(c);
  if (std::fpclassify(x) == FP_SUBNORMAL) add(0.0);
  const double u = lobe_u(c, p.n), s = u * p.k / p.u_tail;
  // s = u * scale carries 3.5 ULP (u 2, scale 0.5, product 1); the tail compares u (3 ULP with slack) with
  // u_tail rounded to float (0.5 ULP).
  const double slack = 4.0 * U * s;
  for (int m = 1; m <= p.k; ++m) {
    if (std::abs(s - m) > slack) continue;
    if (m < p.k) {
      out.push_back(piece_expected(p, s < m ? m : m - 1, s));  // the piece on the other side of boundary m
    } else if (u < p.u_tail) {
      out.push_back({0.0, floor});  // the GPU's u may be past the tail
    } else {
      out.push_back(piece_expected(p, p.k - 1, s));  // or before it
    }
  }
  return out;
}

double ulp(Precision p) { return p == Precision::fp32 ? 0x1p-23 : 0x1p-10; }

double reference_cosine(const Variant& v, float x) {
  if (v.precision == Precision::fp32) return clamp_cosine(x);
  const double t16 = static_cast<double>(static_cast<_Float16>(x));
  const double t = t16 < 1.0 ? std::max(t16, 0.0) : 1.0;  // NaN compares false -> 1
  return 1.0 - t;
}

std::vector<Expected> expected_values(const Variant& v, const ModelInstance& ref, float x) {
  std::vector<Expected> out;
  auto add = [&](double c) {
    c = clamp_cosine(c);
    const double value = ref(c);
    out.push_back({value, tolerance_at(v, ref, c, value)});
  };
  const double c = reference_cosine(v, x);
  add(c);
  // A denormal input may be flushed to 0 (fp32 c, or t in float16).
  if (std::fpclassify(x) == FP_SUBNORMAL) add(v.precision == Precision::fp32 ? 0.0 : 1.0);
  const double n = ref.n(), cc = clamp_cosine(c), u = lobe_u(cc, n), U = ulp(v.precision);
  const LobeShape* shape = ref.shape();
  for (const Branch& b : shape ? branches(v, *shape) : std::vector<Branch>{}) {
    // The GPU's u carries 2 ULP (3 with float16's rounding of n), the threshold b.rel: within that, the GPU
    // may take either side, so the other side's value at the same c is also correct.
    const double slack = 3.0 * U * u + b.rel * b.u_threshold;
    if (std::abs(u - b.u_threshold) <= slack) {
      const double value = other_side(*shape, b.kind, cc, u <= b.u_threshold);
      out.push_back({value, tolerance_at(v, ref, cc, value)});
    }
  }
  return out;
}

std::vector<Expected> expected_brdf_values(const Variant& v, const std::array<float, 4>& params,
                                           std::span<const float> tuple) {
  const double U = ulp(Precision::fp32), ln2 = std::log(2.0);
  const BrdfCosines k{tuple[0], tuple[1], tuple[2], tuple[3]};
  const auto floored = [](double c) { return std::clamp(std::isnan(c) ? 0.0 : c, kMinBrdfCosine, 1.0); };
  const double nl = floored(k.n_dot_l), nv = floored(k.n_dot_v);
  const double c = clamp_cosine(k.n_dot_h), x = 1.0 - c, inexact_x = c < 0.5 ? 1.0 : 0.0;
  std::vector<Expected> out;
  double value = 0.0, rel = 0.0, denominator = 1.0;
  bool underflow_cut = false;
  if (v.glsl_model == gpu::kGlslModelCookTorrance) {
    CookTorranceParams p;
    p.alpha2 = params[0];
    p.f0 = params[1];
    value = cook_torrance(k, p);
    const double e = c > 0.0 ? x * (1.0 + c) / (c * c * p.alpha2) : std::numeric_limits<double>::infinity();
    rel = std::isfinite(e) ? 31.0 + 9.5 * e : 31.0;
    underflow_cut = !(e < 87.0 * (1.0 - 8.0 * U));
    denominator = 4.0 * nl * nv;
  } else {
    AbcParams p;
    p.a = params[0];
    p.b = params[1];
    p.c = params[2];
    p.f0 = params[3];
    value = low_abc(k, p);
    const double bx = p.b * x, w = 1.0 + bx, l2 = std::log2(w), z = p.c * l2;
    const double dw = U * (1.0 + (bx / w) * (1.0 + inexact_x));
    const double log_abs = (w < 2.0 ? 0x1p-21 : 3.0 * U * l2) + dw / ln2;
    const double dz = p.c * log_abs + U * z;
    const double s_rel = ln2 * dz / U + 3.0 + 2.0 * z + 1.0;
    rel = s_rel + 20.0;
    denominator = nl * nv;
  }
  const double floor = 0x1p-126 * (1.0 + 1.0 / denominator);
  out.push_back({value, rel * U * std::abs(value) + floor});
  if (std::fpclassify(tuple[0]) == FP_SUBNORMAL || underflow_cut) out.push_back({0.0, floor});
  return out;
}

}  // namespace fcomb::conform
