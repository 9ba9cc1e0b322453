#version 450
// A deliberately wrong F_COMB: the two-cubic select of fcomb's releases before issue 14 (fcomb_two_cubic_lobe)
// over today's F_COMB block, whose cubic holds the quotient q of c q(u) and whose epicenter holds (1, -0.786, 0)
// -- the engine that updated the host code but not its shader. The harness must fail it.
#extension GL_GOOGLE_include_directive : require
#include "fcomb/cubic.glsl"

layout(constant_id = 0) const int FCOMB_MODEL = FCOMB_MODEL_F_COMB;
layout(local_size_x_id = 1) in;
layout(std430, binding = 0) readonly buffer Cosines { float cosines[]; };
layout(std430, binding = 1) readonly buffer Lobes { FcombLobe lobes[]; };
layout(std430, binding = 2) writeonly buffer Results { float results[]; };
layout(push_constant) uniform Grid { uint cosine_count; uint lobe_count; } grid;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= grid.cosine_count * grid.lobe_count) return;
  results[i] = fcomb_two_cubic_lobe(cosines[i % grid.cosine_count], lobes[i / grid.cosine_count]);
}
