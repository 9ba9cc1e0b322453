#version 450
// Conformance kernel: results[l * cosine_count + i] = model(cosines[i], lobes[l]) for every pair. Inputs come from
// buffers, never constants, so the compiler cannot fold them on the host.
#extension GL_GOOGLE_include_directive : require
#include "fcomb/specular.glsl"

layout(constant_id = 0) const int FCOMB_MODEL = FCOMB_MODEL_F_COMB;
layout(local_size_x_id = 1) in;

layout(std430, binding = 0) readonly buffer Cosines { float cosines[]; };
layout(std430, binding = 1) readonly buffer Lobes { FcombLobe lobes[]; };
layout(std430, binding = 2) writeonly buffer Results { float results[]; };
layout(push_constant) uniform Grid {
  uint cosine_count;
  uint lobe_count;
} grid;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= grid.cosine_count * grid.lobe_count) return;
  uint ci = i % grid.cosine_count, li = i / grid.cosine_count;
  results[i] = fcomb_specular(FCOMB_MODEL, cosines[ci], lobes[li]);
}
