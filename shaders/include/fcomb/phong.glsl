#ifndef FCOMB_PHONG_GLSL
#define FCOMB_PHONG_GLSL
#include "blinn_phong.glsl"

// Phong's lobe (R.V)^n (Phong 1975): the Blinn-Phong function on c = dot(reflect(-L, N), V).
// Domain, error, cost: as fcomb_blinn_phong.
float fcomb_phong(float c_reflect_view, float n) {
  return fcomb_blinn_phong(c_reflect_view, n);
}

// R.V for unit N, L (towards the light) and V (towards the viewer). Cost: 2 dot, 3 mad.
float fcomb_phong_cosine(vec3 N, vec3 L, vec3 V) {
  return dot(reflect(-L, N), V);
}

#endif  // FCOMB_PHONG_GLSL
