// Phong's lobe (R.V)^n (Phong 1975): the same function as Blinn-Phong, evaluated on c = R.V instead of N.H.
// Kept as its own unit because renderers feed it a different cosine, and n means a narrower lobe there
// (for the same look, n_phong ~ n_blinn / 4).
#pragma once

#include "blinn_phong.hpp"

namespace fcomb {

// c = dot(reflect(-L, N), V). Domain and error as blinn_phong.
inline double phong(double c_reflect_view, double n) { return blinn_phong(c_reflect_view, n); }

}  // namespace fcomb
