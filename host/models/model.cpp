#include "model.hpp"

#include <fmt/format.h>

#include "blinn_phong.hpp"
#include "domain.hpp"
#include "f_kub.hpp"
#include "f_kub2.hpp"
#include "f_comb_minimax_pp.hpp"
#include "f_kv.hpp"
#include "fast_pow.hpp"
#include "phong.hpp"
#include "schlick.hpp"
#include "spherical_gaussian.hpp"

namespace fcomb {
namespace {

LobeShape single_cubic_shape(const CubicCoefficients& k) {
  LobeShape s;
  s.n = k.n;
  s.head = s.tail = k.b;
  s.u_junction = -1.0;
  s.u_tail = k.u_tail;
  return s;
}

// F_KV in u: c (1 - 0.786 u) with c = 1 - u/n is 1 - (0.786 + 1/n) u + (0.786/n) u^2, exactly.
LobeShape f_comb_shape(const FcombParameters& p) {
  LobeShape s = single_cubic_shape(p.kub2);
  s.head = {1.0, -(kFkvSlope + 1.0 / p.n), kFkvSlope / p.n, 0.0};
  s.u_junction = p.u_connect;
  s.c_factored = true;
  return s;
}

LobeShape minimax_fcomb_shape(const MinimaxFcomb& x) {
  LobeShape s;
  s.n = x.n;
  s.head = {x.q[0], x.q[1], x.q[2], 0.0};
  s.tail = x.b;
  s.u_junction = x.u_junction;
  s.u_tail = x.u_tail;
  return s;
}

}  // namespace

std::optional<Model> parse_model(std::string_view s) {
  for (Model m : kAllModels) {
    if (s == to_string(m)) return m;
  }
  return std::nullopt;
}

ModelInstance::ModelInstance(Model model, double n, CoeffSource source, std::optional<ConnectSource> connect)
    : model_(model), n_(n), source_(source) {
  if (!supports_source(model, source)) {
    throw DomainError(fmt::format("{}: has no coefficient source {}", to_string(model), to_string(source)));
  }
  require_shininess(n, kMinShininess, kMaxShininess, std::string(to_string(model)));
  switch (model) {
    case Model::blinn_phong:
    case Model::phong:
    case Model::schlick:
    case Model::spherical_gaussian:
    case Model::f_kv:
    case Model::fast_pow: break;  // closed forms of (c, n): nothing to compute
    case Model::f_kub: {
      const auto k = f_kub_coefficients(n, source);
      params_ = k;
      shape_ = single_cubic_shape(k);
      break;
    }
    case Model::f_kub2: {
      const auto k = f_kub2_coefficients(n, source);
      params_ = k;
      shape_ = single_cubic_shape(k);
      break;
    }
    case Model::f_comb: {
      const auto p = f_comb_parameters(n, source, connect.value_or(default_connect_source(source)));
      params_ = p;
      shape_ = f_comb_shape(p);
      break;
    }
    case Model::f_comb_minimax: {
      // The table (5e-8 from the direct fit, no fitting at load) where it reaches, the direct fit below n = 5.
      // per_pixel_fit: the shader's functions of n (f_comb_minimax_pp.hpp), in double.
      const auto x = source == CoeffSource::per_pixel_fit ? minimax_fcomb_per_pixel(n)
                     : n >= kMinimaxTableMinN             ? minimax_fcomb_from_table(n)
                                                          : fit_minimax_fcomb(n);
      params_ = x;
      shape_ = minimax_fcomb_shape(x);
      break;
    }
  }
}

double ModelInstance::operator()(double c) const {
  switch (model_) {
    case Model::blinn_phong: return blinn_phong(c, n_);
    case Model::phong: return phong(c, n_);
    case Model::schlick: return schlick(c, n_);
    case Model::spherical_gaussian: return spherical_gaussian(c, n_);
    case Model::f_kv: return f_kv(c, n_);
    case Model::f_kub: return f_kub(c, std::get<CubicCoefficients>(params_));
    case Model::f_kub2: return f_kub2(c, std::get<CubicCoefficients>(params_));
    case Model::f_comb: return f_comb(c, std::get<FcombParameters>(params_));
    case Model::f_comb_minimax: return minimax_fcomb(c, std::get<MinimaxFcomb>(params_));
    case Model::fast_pow: return fast_pow(c, n_);
  }
  return 0.0;  // unreachable: -Werror=switch keeps every Model above
}

}  // namespace fcomb
