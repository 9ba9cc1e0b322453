#version 450
// A deliberately wrong F_PIECES: max(p, 0) only, no clamp at 1, so where a piece's minimax cubic overshoots the
// peak (piece 0 at t = 0 is 1 + E for some n) the result leaves [0, 1]. The harness must fail it.
#extension GL_GOOGLE_include_directive : require
#include "fcomb/f_pieces.glsl"

layout(local_size_x_id = 1) in;
layout(std430, binding = 0) readonly buffer Cosines { float cosines[]; };
layout(std430, binding = 1) readonly buffer Lobes { FcombPieces lobes[]; };
layout(std430, binding = 2) writeonly buffer Results { float results[]; };
layout(push_constant) uniform Grid { uint cosine_count; uint lobe_count; } grid;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= grid.cosine_count * grid.lobe_count) return;
  FcombPieces p = lobes[i / grid.cosine_count];
  float u = fcomb_lobe_u_from_cosine(cosines[i % grid.cosine_count], p.shape.x);
  float s = u * p.shape.z;
  int k = clamp(int(s), 0, int(p.shape.w) - 1);
  float t = s - float(k);
  vec4 a = p.coeff[k];
  float v = a.x + t * (a.y + t * (a.z + t * a.w));
  results[i] = u < p.shape.y ? max(v, 0.0) : 0.0;
}
