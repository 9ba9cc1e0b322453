// Minimax F_COMB: F_COMB's shape (a quadratic at the peak, a cubic in the falloff, 0 in the tail) with
// coefficients, junction and tail fitted per n by minimax against c^n on the host (fcomb's own, beyond the paper).
//
// In u = n (1 - c) the lobe is f(u) = (1 - u/n)^n on [0, n] (-> e^-u as n grows) and the model is
//   F(u) = q(u) = 1 + a1 u + a2 u^2              for u <= u_junction,
//   F(u) = max(p(u), 0), p = b0 + b1 u + b2 u^2 + b3 u^3   for u_junction < u < u_tail,
//   F(u) = 0                                      for u >= u_tail.
// q is pinned at q(0) = 1 (the peak is exact and, q being decreasing, F never exceeds 1 without a clamp), q and
// p are the minimax polynomials of their pieces (Remez, remez.hpp), and u_junction, u_tail balance the three
// error sources: q's error rises with u_junction, p's falls with it and rises with u_tail, the tail's f(u_tail)
// falls with u_tail. At the optimum all three are equal, E = 0.0018 at n = 5 rising to 0.0052 as n -> inf.
// Then p errs by +E at u_tail, so p(u_tail) = f(u_tail) - E = 0: the tail is continuous (for n >= 5; below, the
// step is < 7e-4). At the junction q and p err by E with opposite signs: F jumps by 2E (0.0104 at large n).
// Continuity is not imposed: its joint optimum (a linear program on a grid, n -> inf, run once
// while designing and not repeated by a test) has E = 0.0060, 16 % more,
// at the 0.006 target itself.
#pragma once

#include <array>
#include <string>

namespace fcomb {

// One material's minimax F_COMB. fcomb_f_comb_minimax (shaders/include/fcomb/f_comb_minimax.glsl) evaluates it
// with minimax_fcomb's comparisons from FcombLobe.epicenter = {1, a1, a2, 0} (the quadratic as a cubic, its 1 and 0
// taken as constants), .cubic = b, .shape = (n, u_tail, u_junction, 0). The shader's missing clamp at 1 is safe:
// q(0) = 1, q decreases on [0, u_junction], p < 1.
struct MinimaxFcomb {
  double n = 0.0;
  std::array<double, 3> q{1.0, 0.0, 0.0};  // 1, a1, a2 (q[0] == 1 exactly)
  std::array<double, 4> b{};               // the falloff cubic, in u
  double u_junction = 0.0, u_tail = 0.0;
  double max_error = 0.0;      // E = max over u in [0, n] of |F - f|, measured on a dense u grid
  double junction_jump = 0.0;  // |q(u_junction) - p(u_junction)|
  double tail_jump = 0.0;      // F(u_tail^-) = max(p(u_tail), 0), the step down to 0 at the tail
};

// Direct fit at n in [1, 10000] (DomainError outside, NaN and inf included): nested 1-D roots (u_tail, then
// u_junction) over warm-started Remez fits, ~100 Remez calls. Deterministic, thread-safe, ~1.2 ms per call.
MinimaxFcomb fit_minimax_fcomb(double n);

// The precomputed table: direct fits at kMinimaxTableNodes nodes uniform in 1/n over [5, 10000], interpolated
// by 4-point Lagrange cubics in 1/n (the fitted parameters are smooth in 1/n and tend to the e^-u fit as n
// grows; cubics in log n over [5, 1000] add 7e-7 with 64 nodes, 5e-8 with 128). For n in [5, 10000]
// (DomainError outside). No fitting at load time (~0.1 ms, the re-measurement): max_error and the jumps are
// re-measured for the interpolated coefficients. Over 3000 n log-spaced in [5, 10000] the table's E exceeds the
// direct fit's by at most 1.7e-8 (at n ~ 5.1); kMinimaxTableAddedError bounds it with margin (re-checked by
// tests/minimax_test.cpp).
inline constexpr int kMinimaxTableNodes = 32;
inline constexpr double kMinimaxTableMinN = 5.0, kMinimaxTableMaxN = 10000.0;
inline constexpr double kMinimaxTableAddedError = 5e-8;
MinimaxFcomb minimax_fcomb_from_table(double n);
// The table's i-th node n (i in [0, kMinimaxTableNodes)), and the C++ text of the table as direct fits at the
// nodes give it now (what f_comb_minimax.cpp stores; regenerate with it after changing the fit).
double minimax_table_node_n(int i);
std::string minimax_fcomb_table_source();

// The model at a cosine: c clamped by clamp_cosine, u = n (1 - c), then the piecewise F above, clamped to
// [0, 1]. The same comparisons as the shader: u <= u_junction -> q; u < u_tail -> max(p, 0); else 0.
double minimax_fcomb(double c, const MinimaxFcomb& m);
// The same model at u >= 0 (NaN gives 0).
double minimax_fcomb_u(double u, const MinimaxFcomb& m);

// E for given coefficients: max |F - f| over a dense u grid on [0, n] (4096 samples per piece plus both
// one-sided limits at the junction and the tail value f(u_tail)). Under-reads the true maximum by <~1e-7.
double minimax_fcomb_measured_error(const MinimaxFcomb& m);

}  // namespace fcomb
