#version 450
// A deliberately wrong F_KUB2: the cosine is clamped but the result is not, so where the cubic overshoots 1
// (n near 1: A2 + B2 + C2 = 1.0005) the result leaves [0, 1]. The harness must fail it.
#extension GL_GOOGLE_include_directive : require
#include "fcomb/cubic.glsl"

layout(constant_id = 0) const int FCOMB_MODEL = FCOMB_MODEL_F_KUB2;
layout(local_size_x_id = 1) in;
layout(std430, binding = 0) readonly buffer Cosines { float cosines[]; };
layout(std430, binding = 1) readonly buffer Lobes { FcombLobe lobes[]; };
layout(std430, binding = 2) writeonly buffer Results { float results[]; };
layout(push_constant) uniform Grid { uint cosine_count; uint lobe_count; } grid;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= grid.cosine_count * grid.lobe_count) return;
  float c = fcomb_clamp_cosine(cosines[i % grid.cosine_count]);
  FcombLobe lobe = lobes[i / grid.cosine_count];
  float u = fcomb_lobe_u(c, lobe.shape.x);
  vec4 b = lobe.cubic;
  results[i] = u <= lobe.shape.y ? b.x + u * (b.y + u * (b.z + u * b.w)) : 0.0;
}
