// F_PIECES (fcomb, beyond the paper): k cubic pieces of equal width in u = n (1 - c) over [0, u_tail], each a
// minimax fit of c^n on its piece (Remez, remez.hpp), chosen in the shader by a cheap index (one mul, one
// float-to-int, one clamp) and taken from the block by selects or by one indexed load; 0 from u_tail on. For
// users who want max abs error <= 1e-3, which F_COMB's shape cannot reach (its minimax floor is ~0.005).
#pragma once

#include <array>

namespace fcomb {

inline constexpr int kMaxPieces = 8;

struct CubicPieces {
  double n = 0.0;
  int k = 0;            // pieces in use, 1..kMaxPieces
  double u_tail = 0.0;  // 0 from here on
  // Piece i covers u in [i h, (i + 1) h), h = u_tail / k, as a cubic in its local t = u / h - i in [0, 1):
  // coefficients of t^0..t^3 (O(1): no cancellation in float32).
  std::array<std::array<double, 4>, kMaxPieces> t_coeff{};
  double max_error = 0.0;  // max |F - c^n| over u in [0, n], measured on a dense grid
};

// The fewest pieces (<= kMaxPieces) that reach max abs error <= target at n in [1, 10000] (DomainError outside,
// or for a target outside [1e-5, 0.1]), with the tail where c^n falls to target / 2, so the cut costs at most half
// the budget. With kMaxPieces not enough, the kMaxPieces fit whose tail is placed to minimise the max error
// (max_error says what it reached): an unreachable target never gets a worse fit than a reachable, larger one.
CubicPieces fit_cubic_pieces(double n, double target = 1e-3);

// The model: the shader's comparisons (index clamped to [0, k - 1]; u < u_tail ? clamp(piece, 0, 1) : 0), c clamped.
double cubic_pieces(double c, const CubicPieces& p);

// Piece i's cubic a0 + t (a1 + t (a2 + t a3)) at local t, unclamped (i in [0, k - 1]; the conformance harness
// evaluates the neighbouring piece where the GPU's index may round the other way).
double cubic_piece(const CubicPieces& p, int i, double t);

// The largest |piece i at t = 1 - piece i + 1 at t = 0| (the pieces are separate minimax fits, so they need not
// meet exactly; 0 for k = 1).
double max_piece_jump(const CubicPieces& p);

}  // namespace fcomb
