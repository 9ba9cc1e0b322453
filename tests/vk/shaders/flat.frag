// Push-constant colour times a specialization constant: checks that graphics pipelines pass spec constants.
#version 450

layout(constant_id = 0) const float kScale = 1.0;
layout(push_constant) uniform Push { vec4 color; } pc;
layout(location = 0) out vec4 out_color;

void main() {
    out_color = pc.color * kScale;
}
