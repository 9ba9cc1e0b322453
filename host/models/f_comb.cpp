#include "f_comb.hpp"

#include <cmath>

#include "connect.hpp"
#include "domain.hpp"
#include "f_kub2.hpp"
#include "f_kv.hpp"
#include "lobe_variable.hpp"

namespace fcomb {

FcombParameters f_comb_parameters(double n, CoeffSource coeffs, ConnectSource connect) {
  FcombParameters p;
  p.n = n;
  p.kub2 = f_kub2_coefficients(n, coeffs);
  p.coeff_source = coeffs;
  p.connect_source = connect;
  switch (connect) {
    case ConnectSource::exact: {
      const auto u = connect_u_exact(p.kub2);
      p.connect_fallback = !u.has_value();
      p.u_connect = u ? *u : -n * std::expm1(-kFkub2JunctionExponent / n);
      break;
    }
    case ConnectSource::paper_precise: p.u_connect = connect_u_from_angle(connect_angle_paper_precise(n), n); break;
    case ConnectSource::paper_simplified:
      p.u_connect = connect_u_from_angle(connect_angle_paper_simplified(n), n);
      break;
  }
  return p;
}

double f_comb(double c, const FcombParameters& p) {
  c = clamp_cosine(c);
  return lobe_u(c, p.n) <= p.u_connect ? f_kv(c, p.n) : f_kub2(c, p.kub2);
}

}  // namespace fcomb
