#ifndef FCOMB_SPECULAR_GLSL
#define FCOMB_SPECULAR_GLSL
// One entry point over every model, selected by an integer the caller makes a specialization constant:
//   layout(constant_id = 0) const int FCOMB_MODEL = FCOMB_MODEL_F_COMB;
//   ... fcomb_specular(FCOMB_MODEL, NdotH, lobe) ...
// With a constant model the switch folds away and the pipeline holds only that model's code.
#include "blinn_phong.glsl"
#include "f_comb.glsl"
#include "f_comb_minimax.glsl"
#include "f_comb_minimax_pp.glsl"
#include "f_kub.glsl"
#include "f_kub2.glsl"
#include "f_kv.glsl"
#include "fast_pow.glsl"
#include "paper_fits.glsl"
#include "phong.glsl"
#include "schlick.glsl"
#include "spherical_gaussian.glsl"

// c: N.H for the Blinn family, R.V for FCOMB_MODEL_PHONG. Unknown ids give 0.
float fcomb_specular(int model, float c, FcombLobe lobe) {
  float n = lobe.shape.x;
  switch (model) {
    case FCOMB_MODEL_BLINN_PHONG: return fcomb_blinn_phong(c, n);
    case FCOMB_MODEL_PHONG: return fcomb_phong(c, n);
    case FCOMB_MODEL_SCHLICK: return fcomb_schlick(c, n);
    case FCOMB_MODEL_SPHERICAL_GAUSSIAN: return fcomb_spherical_gaussian(c, n);
    case FCOMB_MODEL_F_KV: return fcomb_f_kv(c, n);
    case FCOMB_MODEL_F_KUB: return fcomb_f_kub(c, lobe);
    case FCOMB_MODEL_F_KUB2: return fcomb_f_kub2(c, lobe);
    case FCOMB_MODEL_F_COMB: return fcomb_f_comb(c, lobe);
    case FCOMB_MODEL_F_COMB_FIT: return fcomb_f_comb_fit(c, n);
    case FCOMB_MODEL_F_COMB_MINIMAX: return fcomb_f_comb_minimax(c, lobe);
    case FCOMB_MODEL_F_COMB_MINIMAX_PP: return fcomb_f_comb_minimax_pp(c, n);
    case FCOMB_MODEL_FAST_POW: return fcomb_fast_pow(c, n);
  }
  return 0.0;
}

#endif  // FCOMB_SPECULAR_GLSL
