#version 450
// A deliberately wrong kernel: correct F_COMB, but every 97th result is never written. The harness must notice
// (its output buffer is sentinel-filled) rather than read stale memory as a result.
#extension GL_GOOGLE_include_directive : require
#include "fcomb/specular.glsl"

layout(constant_id = 0) const int FCOMB_MODEL = FCOMB_MODEL_F_COMB;
layout(local_size_x_id = 1) in;
layout(std430, binding = 0) readonly buffer Cosines { float cosines[]; };
layout(std430, binding = 1) readonly buffer Lobes { FcombLobe lobes[]; };
layout(std430, binding = 2) writeonly buffer Results { float results[]; };
layout(push_constant) uniform Grid { uint cosine_count; uint lobe_count; } grid;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= grid.cosine_count * grid.lobe_count || i % 97u == 0u) return;
  results[i] = fcomb_specular(FCOMB_MODEL, cosines[i % grid.cosine_count], lobes[i / grid.cosine_count]);
}
