#version 450
// A deliberately wrong F_COMB: the library's c q(u) form without the cosine clamp, so c > 1 (unnormalised vectors)
// gives u < 0, the epicenter side, and c (1 - 0.786 u) > 1. The harness must fail it.
#extension GL_GOOGLE_include_directive : require
#include "fcomb/f_kv.glsl"

layout(constant_id = 0) const int FCOMB_MODEL = FCOMB_MODEL_F_COMB;
layout(local_size_x_id = 1) in;
layout(std430, binding = 0) readonly buffer Cosines { float cosines[]; };
layout(std430, binding = 1) readonly buffer Lobes { FcombLobe lobes[]; };
layout(std430, binding = 2) writeonly buffer Results { float results[]; };
layout(push_constant) uniform Grid { uint cosine_count; uint lobe_count; } grid;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= grid.cosine_count * grid.lobe_count) return;
  float c = cosines[i % grid.cosine_count];
  FcombLobe lobe = lobes[i / grid.cosine_count];
  float u = fcomb_lobe_u(c, lobe.shape.x);
  bool epicenter = u <= lobe.shape.z;
  float q0 = epicenter ? 1.0 : lobe.cubic.x;
  float q1 = epicenter ? -FCOMB_F_KV_SLOPE : lobe.cubic.y;
  float q2 = epicenter ? 0.0 : lobe.cubic.z;
  results[i] = u < lobe.shape.y ? c * (q0 + u * (q1 + u * q2)) : 0.0;
}
