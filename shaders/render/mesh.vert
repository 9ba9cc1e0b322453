// World transform per draw from the Draws SSBO; normals by the inverse-transpose (correct under non-uniform scale),
// left unnormalised here because interpolation would denormalise them anyway.
#version 450
#extension GL_GOOGLE_include_directive : require

#include "render_layout.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;

layout(location = 0) out vec3 v_world;
layout(location = 1) out vec3 v_normal;

void main() {
  RenderDraw d = draws[pc.draw];
  vec4 world = d.world * vec4(in_position, 1.0);
  v_world = world.xyz;
  v_normal = mat3(d.normal) * in_normal;
  gl_Position = frame.view_proj * world;
}
