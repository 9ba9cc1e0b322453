#version 450
// The engine's side of fcomb: the library include, the model as a specialization constant, the std140 block the
// host fills with fcomb::gpu::lobe_params (docs/engine-integration.md).
#extension GL_GOOGLE_include_directive : require
#include "fcomb/specular.glsl"

layout(local_size_x = 64) in;
// One pipeline per model in use; the switch in fcomb_specular folds to that model.
layout(constant_id = 0) const int FCOMB_MODEL = FCOMB_MODEL_F_COMB;
layout(std140, binding = 0) uniform Materials { FcombLobe lobes[16]; };
layout(std430, binding = 1) readonly buffer Cosines { vec4 inputs[]; };  // N.H, material index
layout(std430, binding = 2) writeonly buffer Results { float results[]; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= uint(inputs.length())) return;
    results[i] = fcomb_specular(FCOMB_MODEL, inputs[i].x, lobes[uint(inputs[i].y) & 15u]);
}
