// fp16 in and out through 16-bit storage buffers: out[i] = in[i] * 2 + 1.
#version 450
#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require
#extension GL_EXT_shader_16bit_storage : require

layout(local_size_x = 64) in;

layout(push_constant) uniform Push { uint n; } pc;
layout(std430, binding = 0) readonly buffer Input { float16_t values[]; } src;
layout(std430, binding = 1) writeonly buffer Output { float16_t values[]; } dst;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.n) {
        return;
    }
    dst.values[i] = src.values[i] * float16_t(2.0) + float16_t(1.0);
}
