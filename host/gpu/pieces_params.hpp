// The F_PIECES parameter block (GLSL struct FcombPieces in shaders/include/fcomb/f_pieces.glsl), filled from a
// host fit (fcomb::fit_cubic_pieces).
#pragma once

#include <cstddef>

#include "models/f_pieces.hpp"

namespace fcomb::gpu {

inline constexpr int kMaxPieces = fcomb::kMaxPieces;  // FCOMB_MAX_PIECES

// Mirrors `struct FcombPieces { vec4 shape; vec4 coeff[FCOMB_MAX_PIECES]; }`: vec4 members only, so the layout is
// the same under std140 (UBO; an array of vec4 has a 16-byte stride there too) and std430 (SSBO), and arrays of
// it have a 144-byte stride.
struct alignas(16) PiecesParams {
  float shape[4];              // n, u_tail, k / u_tail (index scale), k
  float coeff[kMaxPieces][4];  // piece i: t^0..t^3 in its local t = u k / u_tail - i; 0 for i >= k
};
static_assert(offsetof(PiecesParams, shape) == 0);
static_assert(offsetof(PiecesParams, coeff) == 16);
static_assert(sizeof(PiecesParams::coeff[0]) == 16);
static_assert(sizeof(PiecesParams) == 16 + 16 * kMaxPieces);
static_assert(sizeof(PiecesParams) == 144);

// The block for one fit. Conversion to float rounds each value to nearest; the scale is k / u_tail computed in
// double and rounded once.
PiecesParams pieces_params(const CubicPieces& p);

}  // namespace fcomb::gpu
