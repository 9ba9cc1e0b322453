// Vector-level entry point for the physically based specular BRDFs (Cook-Torrance, Löw ABC): the four cosines from
// N, L, V and one switch over the model id, which folds away when the id is a specialization constant.
// Library GLSL: no #version, no bindings; Vulkan GLSL 450 and GLSL ES 3.00 and later.
#ifndef FCOMB_BRDF_GLSL
#define FCOMB_BRDF_GLSL
#include "cook_torrance.glsl"
#include "low_abc.glsl"

// Whether `model` is one of the BRDF ids here (not a lobe of c for fcomb_specular).
bool fcomb_is_brdf_model(int model) {
  return model == FCOMB_MODEL_COOK_TORRANCE || model == FCOMB_MODEL_LOW_ABC;
}

// The specular BRDF f (1/sr) from cosines. params, host-computed per material (fcomb::render::make_coefficients):
//   FCOMB_MODEL_COOK_TORRANCE: (alpha^2, F0, -, -);  FCOMB_MODEL_LOW_ABC: (A, B, C, F0). Unknown ids give 0.
float fcomb_brdf_specular_cosines(int model, float NoL, float NoV, float NoH, float VoH, vec4 params) {
  switch (model) {
    case FCOMB_MODEL_COOK_TORRANCE: return fcomb_cook_torrance(NoL, NoV, NoH, VoH, params.x, params.y);
    case FCOMB_MODEL_LOW_ABC: return fcomb_low_abc(NoL, NoV, NoH, VoH, params.x, params.y, params.z, params.w);
  }
  return 0.0;
}

// The same from unit vectors N (normal), L (towards the light), V (towards the viewer). H = normalize(L + V); for
// L = -V there is no half vector and the result is 0. Cost: 4 dot, 1 add (vec3), 1 inversesqrt, 1 cmp, 1 select
// on top of the model.
float fcomb_brdf_specular(int model, vec3 N, vec3 L, vec3 V, vec4 params) {
  vec3 h = L + V;
  float h2 = dot(h, h);
  if (!(h2 > 1e-20)) return 0.0;
  vec3 H = h * inversesqrt(h2);
  return fcomb_brdf_specular_cosines(model, dot(N, L), dot(N, V), dot(N, H), dot(V, H), params);
}

#endif  // FCOMB_BRDF_GLSL
