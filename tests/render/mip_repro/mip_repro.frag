// mip_repro's fragment shader. MODE (specialization constant 0) picks how the texture is read; compile with
// -DUV_QUALIFIER=centroid for the centroid-qualified variant (glslc -DUV_QUALIFIER=centroid).
#version 450

#ifndef UV_QUALIFIER
#define UV_QUALIFIER
#endif

layout(constant_id = 0) const int MODE = 0;

layout(set = 0, binding = 0) uniform sampler2D tex;

struct UvTransform {
  vec4 row0;  // w > 0.5 selects TEXCOORD_1 (as fcomb's RenderUvTransform)
  vec4 row1;
};

layout(location = 0) UV_QUALIFIER in vec2 v_uv0;
layout(location = 1) UV_QUALIFIER in vec2 v_uv1;
layout(location = 2) UV_QUALIFIER in vec2 v_slot;

// The same transforms in a storage buffer (fcomb: `readonly buffer Materials`, indexed by a push constant) and in
// a uniform buffer.
layout(std430, set = 0, binding = 1) readonly buffer Transforms {
  UvTransform xf[];
} ssbo;
layout(std140, set = 0, binding = 2) uniform TransformsUbo {
  UvTransform xf[2];
} ubo;

layout(location = 0) out vec4 o;

layout(push_constant) uniform Push {
  mat4 mvp;
  vec4 row0;
  vec4 row1;
  uvec4 index;
} pc;

// fcomb's slot_uv (shade_textured.frag): the TEXCOORD set chosen by a uniform, through a 2x3 transform.
vec2 slot_uv(UvTransform t) {
  vec3 uv = vec3(t.row0.w > 0.5 ? v_uv1 : v_uv0, 1.0);
  return vec2(dot(t.row0.xyz, uv), dot(t.row1.xyz, uv));
}
vec2 slot_uv() { return slot_uv(UvTransform(pc.row0, pc.row1)); }

// Candidate fix: the same uv, with explicit gradients taken of the varyings (valid in helper lanes) and mapped by
// the transform's linear part in each lane. The derivatives are taken before any selection.
vec4 texture_slot_grad(sampler2D s, UvTransform t) {
  vec2 dx0 = dFdx(v_uv0), dy0 = dFdy(v_uv0), dx1 = dFdx(v_uv1), dy1 = dFdy(v_uv1);
  bool second = t.row0.w > 0.5;
  vec2 dx = second ? dx1 : dx0, dy = second ? dy1 : dy0;
  mat2 linear = mat2(t.row0.x, t.row1.x, t.row0.y, t.row1.y);  // columns
  return textureGrad(s, slot_uv(t), linear * dx, linear * dy);
}

void main() {
  vec2 uv = v_uv0;
  if (MODE == 0) {  // implicit derivatives of the varying
    o = texture(tex, uv);
  } else if (MODE == 1) {  // implicit derivatives, uv through fcomb's slot transform
    o = texture(tex, slot_uv());
  } else if (MODE == 2) {  // explicit gradients, dFdx/dFdy of the varying
    o = textureGrad(tex, uv, dFdx(uv), dFdy(uv));
  } else if (MODE == 3) {  // level 0
    o = textureLod(tex, uv, 0.0);
  } else if (MODE == 4) {
    o = textureGrad(tex, uv, dFdxFine(uv), dFdyFine(uv));
  } else if (MODE == 5) {
    o = textureGrad(tex, uv, dFdxCoarse(uv), dFdyCoarse(uv));
  } else if (MODE == 6) {  // gradients of the pixel-centre value
    vec2 c = interpolateAtOffset(v_uv0, vec2(0.0));
    o = textureGrad(tex, uv, dFdx(c), dFdy(c));
  } else if (MODE == 7) {  // sample at the pixel centre, implicit derivatives
    o = texture(tex, interpolateAtOffset(v_uv0, vec2(0.0)));
  } else if (MODE == 8) {  // slot transform, explicit gradients of its result
    vec2 s = slot_uv();
    o = textureGrad(tex, s, dFdx(s), dFdy(s));
  } else if (MODE == 9) {  // fcomb's case: implicit derivatives of uv through a storage-buffer transform
    o = texture(tex, slot_uv(ssbo.xf[pc.index.x]));
  } else if (MODE == 10) {  // the transform from a uniform buffer
    o = texture(tex, slot_uv(ubo.xf[pc.index.x]));
  } else if (MODE == 11) {  // fix candidate: explicit gradients of the varyings through the storage-buffer transform
    o = texture_slot_grad(tex, ssbo.xf[pc.index.x]);
  } else if (MODE == 12) {  // fix candidate: the transform applied in the vertex shader
    o = texture(tex, v_slot);
  } else if (MODE == 13) {  // the storage-buffer transform's uv, but implicit derivatives of the varying
    vec2 s = slot_uv(ssbo.xf[pc.index.x]);
    o = textureGrad(tex, s, dFdx(v_uv0), dFdy(v_uv0));
  } else if (MODE == 20) {  // diagnostic: textureQueryLod (x: level accessed, y: raw LOD)
    o = vec4(textureQueryLod(tex, uv), 0.0, 1.0);
  } else if (MODE == 23) {  // diagnostic: textureQueryLod of the storage-buffer slot uv
    o = vec4(textureQueryLod(tex, slot_uv(ssbo.xf[pc.index.x])), 0.0, 1.0);
  } else if (MODE == 24) {  // diagnostic: derivatives in texels of the storage-buffer slot uv
    vec2 size = vec2(textureSize(tex, 0)), s = slot_uv(ssbo.xf[pc.index.x]);
    o = vec4(length(dFdx(s) * size), length(dFdy(s) * size), 0.0, 1.0);
  } else if (MODE == 21) {  // diagnostic: derivatives in texels
    vec2 size = vec2(textureSize(tex, 0));
    o = vec4(length(dFdx(uv) * size), length(dFdy(uv) * size), 0.0, 1.0);
  } else if (MODE == 22) {  // diagnostic: where the shader ran within the pixel
    o = vec4(fract(gl_FragCoord.xy), 0.0, 1.0);
  }
}
