// The catalogue of lobe models: names shared with the GLSL, and one evaluable instance per (model, n, source).
#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <variant>

#include "coeff_source.hpp"
#include "cubic.hpp"
#include "f_comb.hpp"
#include "f_comb_minimax.hpp"

namespace fcomb {

enum class Model { blinn_phong, phong, schlick, spherical_gaussian, f_kv, f_kub, f_kub2, f_comb, f_comb_minimax };

inline constexpr std::array<Model, 9> kAllModels{Model::blinn_phong, Model::phong,  Model::schlick,
                                                 Model::spherical_gaussian, Model::f_kv, Model::f_kub,
                                                 Model::f_kub2, Model::f_comb, Model::f_comb_minimax};

// snake_case name, equal to the GLSL function name: "f_comb", "blinn_phong", ...
std::string_view to_string(Model m);
std::optional<Model> parse_model(std::string_view s);
// Whether the model takes host-computed coefficients (and so a CoeffSource).
bool has_coefficients(Model m);
// Whether `source` applies to `m` at all (paper_fit exists only for F_KUB2 and F_COMB; the minimax F_COMB is
// fcomb's own fit and has only `exact`).
bool supports_source(Model m, CoeffSource source);

// One model at one shininess with its coefficients resolved; evaluate with operator().
class ModelInstance {
 public:
  // Throws DomainError for n outside the source's validity or a source the model does not have.
  ModelInstance(Model model, double n, CoeffSource source = CoeffSource::exact,
                std::optional<ConnectSource> connect = std::nullopt);

  double operator()(double c) const;

  Model model() const { return model_; }
  double n() const { return n_; }
  CoeffSource source() const { return source_; }
  const CubicCoefficients* cubic() const { return std::get_if<CubicCoefficients>(&params_); }
  const FcombParameters* comb() const { return std::get_if<FcombParameters>(&params_); }
  const MinimaxFcomb* minimax() const { return std::get_if<MinimaxFcomb>(&params_); }

 private:
  Model model_;
  double n_;
  CoeffSource source_;
  std::variant<std::monostate, CubicCoefficients, FcombParameters, MinimaxFcomb> params_;
};

}  // namespace fcomb
