#version 450
// The float16 path through SPIRV-Cross: explicit float16_t (not RelaxedPrecision) becomes MSL half and HLSL
// half / min16float.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require
#include "fcomb/f16.glsl"

layout(local_size_x = 64) in;
layout(std140, binding = 0) uniform Materials { FcombLobe lobes[16]; };
layout(std430, binding = 1) readonly buffer Inputs { vec4 inputs[]; };  // t = 1 - N.H, material index
layout(std430, binding = 2) writeonly buffer Results { float results[]; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= uint(inputs.length())) return;
    FcombLobe16 lobe = fcomb_lobe16(lobes[uint(inputs[i].y) & 15u]);
    results[i] = float(fcomb_f_comb_f16(float16_t(inputs[i].x), lobe));
}
