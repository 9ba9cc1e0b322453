#version 450
// The same kernel through the single-file build: fcomb.glsl has every float32 model and no includes of its own.
#extension GL_GOOGLE_include_directive : require
#include "fcomb.glsl"

layout(local_size_x = 64) in;
layout(constant_id = 0) const int FCOMB_MODEL = FCOMB_MODEL_F_COMB;
layout(std140, binding = 0) uniform Materials { FcombLobe lobes[16]; };
layout(std430, binding = 1) readonly buffer Cosines { vec4 inputs[]; };
layout(std430, binding = 2) writeonly buffer Results { float results[]; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= uint(inputs.length())) return;
    results[i] = fcomb_specular(FCOMB_MODEL, inputs[i].x, lobes[uint(inputs[i].y) & 15u]);
}
