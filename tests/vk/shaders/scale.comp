// out[i] = in[i] * k + i with k a specialization constant; n from push constants guards the tail.
#version 450

layout(local_size_x_id = 0) in;
layout(constant_id = 1) const float k = 1.0;

layout(push_constant) uniform Push { uint n; } pc;
layout(std430, binding = 0) readonly buffer Input { float values[]; } src;
layout(std430, binding = 1) writeonly buffer Output { float values[]; } dst;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.n) {
        return;
    }
    // precise: no FMA contraction, so the host's separate multiply and add match bit for bit.
    precise float r = src.values[i] * k + float(i);
    dst.values[i] = r;
}
