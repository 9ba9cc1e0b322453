// fp32 in, fp16 arithmetic, fp32 out: out[i] = float(half(in[i]) * 2 + 0.5).
#version 450
#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require

layout(local_size_x = 64) in;

layout(push_constant) uniform Push { uint n; } pc;
layout(std430, binding = 0) readonly buffer Input { float values[]; } src;
layout(std430, binding = 1) writeonly buffer Output { float values[]; } dst;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.n) {
        return;
    }
    float16_t h = float16_t(src.values[i]);
    h = h * float16_t(2.0) + float16_t(0.5);
    dst.values[i] = float(h);
}
