#include "model.hpp"

#include <fmt/format.h>

#include "blinn_phong.hpp"
#include "domain.hpp"
#include "f_kub.hpp"
#include "f_kub2.hpp"
#include "f_kv.hpp"
#include "phong.hpp"
#include "schlick.hpp"
#include "spherical_gaussian.hpp"

namespace fcomb {

std::string_view to_string(Model m) {
  switch (m) {
    case Model::blinn_phong: return "blinn_phong";
    case Model::phong: return "phong";
    case Model::schlick: return "schlick";
    case Model::spherical_gaussian: return "spherical_gaussian";
    case Model::f_kv: return "f_kv";
    case Model::f_kub: return "f_kub";
    case Model::f_kub2: return "f_kub2";
    case Model::f_comb: return "f_comb";
    case Model::f_comb_minimax: return "f_comb_minimax";
  }
  return "?";
}

std::optional<Model> parse_model(std::string_view s) {
  for (Model m : kAllModels) {
    if (s == to_string(m)) return m;
  }
  return std::nullopt;
}

bool has_coefficients(Model m) {
  return m == Model::f_kub || m == Model::f_kub2 || m == Model::f_comb || m == Model::f_comb_minimax;
}

bool supports_source(Model m, CoeffSource source) {
  if (!has_coefficients(m) || m == Model::f_comb_minimax) return source == CoeffSource::exact;
  if (source == CoeffSource::paper_fit) return m != Model::f_kub;
  return true;
}

ModelInstance::ModelInstance(Model model, double n, CoeffSource source, std::optional<ConnectSource> connect)
    : model_(model), n_(n), source_(source) {
  if (!supports_source(model, source)) {
    throw DomainError(fmt::format("{}: has no coefficient source {}", to_string(model), to_string(source)));
  }
  require_shininess(n, kMinShininess, kMaxShininess, std::string(to_string(model)));
  switch (model) {
    case Model::f_kub: params_ = f_kub_coefficients(n, source); break;
    case Model::f_kub2: params_ = f_kub2_coefficients(n, source); break;
    case Model::f_comb: params_ = f_comb_parameters(n, source, connect.value_or(default_connect_source(source))); break;
    // The table (5e-8 from the direct fit, no fitting at load) where it reaches, the direct fit below n = 5.
    case Model::f_comb_minimax:
      params_ = n >= kMinimaxTableMinN ? minimax_fcomb_from_table(n) : fit_minimax_fcomb(n);
      break;
    default: break;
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
  }
  return 0.0;
}

}  // namespace fcomb
