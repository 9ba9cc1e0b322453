#version 450
// A deliberately wrong F_COMB: the cosine is not clamped, so c > 1 (unnormalised vectors) extrapolates the
// epicenter quadratic above 1 and c < 0 reaches the cubic far outside its fit. The harness must fail it.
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
  float c = cosines[i % grid.cosine_count];
  FcombLobe lobe = lobes[i / grid.cosine_count];
  float u = fcomb_lobe_u(c, lobe.shape.x);
  vec4 k = u <= lobe.shape.z ? lobe.epicenter : lobe.cubic;
  results[i] = u <= lobe.shape.y ? k.x + u * (k.y + u * (k.z + u * k.w)) : 0.0;
}
