#ifndef FCOMB_F_PIECES_GLSL
#define FCOMB_F_PIECES_GLSL
#include "lobe.glsl"

// F_PIECES (fcomb, beyond the paper; README "k pieces"): k <= FCOMB_MAX_PIECES cubic pieces of equal width
// h = u_tail / k in u = n (1 - c) over [0, u_tail), each a minimax (Remez) fit of c^n on its piece written in its
// local t = u / h - i in [0, 1), so its coefficients are O(1) (|a_j| <= 2.93 for every n in [1, 10000]: no
// cancellation in float32). 0 from u_tail on. Fitted on the host: fcomb::fit_cubic_pieces (host/models/f_pieces.hpp),
// block filled by fcomb::gpu::pieces_params (host/gpu/pieces_params.hpp, 144 bytes, std140 == std430).
//   shape = (n, u_tail, k / u_tail (the index scale), k)
//   coeff[i] = (a0, a1, a2, a3): piece i is a0 + t (a1 + t (a2 + t a3)); entries >= k are unused.
// The pieces are not exactly continuous: neighbouring minimax fits meet within 2 E (E the max error; measured
// jumps <= 9.8e-4 over n in [1, 10000] at the 1e-3 target, 5.2e-4 at n = 80).
#define FCOMB_MAX_PIECES 8  // fcomb::kMaxPieces; fcomb_f_pieces' select list below is written out for 8
struct FcombPieces {
  vec4 shape;
  vec4 coeff[FCOMB_MAX_PIECES];
};

// Two ways in, same arithmetic:
//   fcomb_f_pieces(c, block): the block by value (a copy in registers); the piece's coefficients are picked by a
//     chain of selects over the FCOMB_MAX_PIECES entries, never by indexing a local array (which lavapipe puts
//     in per-lane scratch memory; the timings of both entry points: README, speed table).
//   fcomb_f_pieces_index(c, block.shape) then fcomb_f_pieces_at(c, block.shape, i, block.coeff[i]) with the
//     engine's own UBO/SSBO member: one computed-index vec4 load from the buffer, no select chain (a gather per
//     lane on lavapipe; on GPUs a uniform/constant-cache read, serialised when lanes' i differ).
//
// The index: s = u k / u_tail, i = int(s) clamped to [0, k - 1] (an out-of-range or NaN s converts to an undefined
// int, which the clamp makes a valid index; the result is then 0 or the last piece anyway), u = n (1 - c) from the
// unclamped c as the cubic models do. Cost: 1 add, 2 mul, 1 cmp, 1 select, 2 f2i, 1 iadd, 1 clamp.
int fcomb_f_pieces_index(float c, vec4 shape) {
  float u = fcomb_lobe_u_from_cosine(c, shape.x);
  return clamp(int(u * shape.z), 0, int(shape.w) - 1);
}

// c^n within the host fit's max error: <= 1e-3 absolute for every n in [1, 10000] with k <= 5 at the default
// target (measured: 6.9e-4 at n = 80, 8.4e-4 at n = 10000; README "k pieces"), given i =
// fcomb_f_pieces_index(c, shape) and a = coeff[i]. Domain: any c (c > 1 acts as 1; c <= 0 and NaN give 0,
// because then u >= n >= u_tail or u is NaN and the comparison is false), n in [1, 10000]. Result in [0, 1]: a
// minimax cubic may overshoot 1 by up to E (at small n), hence clamp, not only max. t = s - i is exact (Sterbenz
// for s in [i, 2i], t = s for i = 0; a compiler may fuse it with s = u scale into one fma, which is closer still).
// Near an integer s the GPU may take the neighbouring piece; that moves the result by at most the jump there
// (<= 2 E). Error vs the double formula (float32): t carries ~3.5 ULP of s (<= 8) absolutely, Horner on O(1)
// terms: 2.5e-7 measured on lavapipe (`fcomb conform`, variants f_pieces and f_pieces_indexed; 0.24 of the derived
// tolerance). Cost (with the index's u shared once inlined): 1 mul, 1 i2f, 1 sub, 3 mad, 1 clamp, 1 cmp,
// 1 select. fp16: none. s in [4, 8) rounds to 2^-8 in float16, so t carries up to 2^-9 absolute, which the
// pieces' slopes (|dp/dt| = h |d c^n / du| up to ~1.5) turn into ~3e-3, three times the 1e-3 this model exists
// for, before the float16 rounding of u and of the result; a float16 lobe should use F_COMB or the minimax F_COMB.
float fcomb_f_pieces_at(float c, vec4 shape, int i, vec4 a) {
  float u = fcomb_lobe_u_from_cosine(c, shape.x);
  float t = u * shape.z - float(i);
  float v = a.x + t * (a.y + t * (a.z + t * a.w));
  return u < shape.y ? clamp(v, 0.0, 1.0) : 0.0;
}

// The whole model from the block by value: as fcomb_f_pieces_at, the coefficients chosen by selects. Cost: the
// index, 7 int cmp + 7 vec4 select (28 scalar), then fcomb_f_pieces_at: 24 SPIR-V ops counted by `fcomb bench`
// (the vec4 selects count once each).
float fcomb_f_pieces(float c, FcombPieces p) {
  int i = fcomb_f_pieces_index(c, p.shape);
  // Unrolled by hand, with mix(x, y, bvec4) (an OpSelect): a loop or ?: on vec4 leaves glslang's SPIR-V with a
  // dynamically indexed local array and branches. One line per entry 1..FCOMB_MAX_PIECES - 1.
  vec4 a = p.coeff[0];
  a = mix(a, p.coeff[1], bvec4(i >= 1));
  a = mix(a, p.coeff[2], bvec4(i >= 2));
  a = mix(a, p.coeff[3], bvec4(i >= 3));
  a = mix(a, p.coeff[4], bvec4(i >= 4));
  a = mix(a, p.coeff[5], bvec4(i >= 5));
  a = mix(a, p.coeff[6], bvec4(i >= 6));
  a = mix(a, p.coeff[7], bvec4(i >= 7));
  return fcomb_f_pieces_at(c, p.shape, i, a);
}

#endif  // FCOMB_F_PIECES_GLSL
