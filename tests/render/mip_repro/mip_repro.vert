// mip_repro's vertex shader: a plane through a push-constant matrix; two uv sets (like fcomb's TEXCOORD_0/1), and
// v_slot: the slot's uv computed here from the storage-buffer transform (candidate fix "transform per vertex").
#version 450

struct UvTransform {
  vec4 row0;  // w > 0.5 selects TEXCOORD_1 (as fcomb's RenderUvTransform)
  vec4 row1;
};

layout(location = 0) in vec3 in_pos;
layout(location = 1) in vec2 in_uv;

layout(location = 0) out vec2 v_uv0;
layout(location = 1) out vec2 v_uv1;
layout(location = 2) out vec2 v_slot;

layout(std430, set = 0, binding = 1) readonly buffer Transforms {
  UvTransform xf[];
} ssbo;

layout(push_constant) uniform Push {
  mat4 mvp;
  vec4 row0;  // the same transforms in push constants (no buffer load)
  vec4 row1;
  uvec4 index;  // x: which transform of the buffers
} pc;

void main() {
  v_uv0 = in_uv;
  v_uv1 = in_uv * 0.5;  // TEXCOORD_1: half of TEXCOORD_0; transform 1 scales it back by 2
  UvTransform t = ssbo.xf[pc.index.x];
  vec3 uv = vec3(t.row0.w > 0.5 ? v_uv1 : v_uv0, 1.0);
  v_slot = vec2(dot(t.row0.xyz, uv), dot(t.row1.xyz, uv));
  gl_Position = pc.mvp * vec4(in_pos, 1.0);
}
