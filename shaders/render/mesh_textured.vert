// mesh.vert plus what materials with textures, vertex colours or alpha masks need: both uv sets, COLOR_0 and the
// tangent (xyz by the world matrix, as a direction on the surface; w, the bitangent sign, passed through).
#version 450
#extension GL_GOOGLE_include_directive : require

#include "render_layout.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv0;
layout(location = 3) in vec2 in_uv1;
layout(location = 4) in vec4 in_color;
layout(location = 5) in vec4 in_tangent;

layout(location = 0) out vec3 v_world;
layout(location = 1) out vec3 v_normal;
layout(location = 2) out vec2 v_uv0;
layout(location = 3) out vec2 v_uv1;
layout(location = 4) out vec4 v_color;
layout(location = 5) out vec4 v_tangent;

void main() {
  RenderDraw d = draws[pc.draw];
  vec4 world = d.world * vec4(in_position, 1.0);
  v_world = world.xyz;
  v_normal = mat3(d.normal) * in_normal;
  v_uv0 = in_uv0;
  v_uv1 = in_uv1;
  v_color = in_color;
  v_tangent = vec4(mat3(d.world) * in_tangent.xyz, in_tangent.w);
  gl_Position = frame.view_proj * world;
}
