// F_COMB: F_KV in the highlight's epicenter (gamma < connect(n)), F_KUB2 in its falloff (paper sec. 3).
#pragma once

#include "coeff_source.hpp"
#include "cubic.hpp"

namespace fcomb {

struct FcombParameters {
  double n = 0.0;
  CubicCoefficients kub2;
  double u_connect = 0.0;  // F_KV for u <= u_connect, F_KUB2 beyond
  // True where F_KV and F_KUB2 do not cross (exact connect at small n): the junction is then placed at the
  // paper's 0.6 level point u_E = n (1 - exp(-0.511/n)), and F_COMB jumps there by |F_KV(u_E) - 0.6|.
  bool connect_fallback = false;
  CoeffSource coeff_source = CoeffSource::exact;
  ConnectSource connect_source = ConnectSource::exact;
};

// Throws DomainError for n outside the sources' validity. Where F_KV and F_KUB2 never cross, see
// connect_fallback.
FcombParameters f_comb_parameters(double n, CoeffSource coeffs, ConnectSource connect);
inline FcombParameters f_comb_parameters(double n, CoeffSource coeffs) {
  return f_comb_parameters(n, coeffs, default_connect_source(coeffs));
}

// The model, in [0, 1] for any c.
double f_comb(double c, const FcombParameters& p);

}  // namespace fcomb
