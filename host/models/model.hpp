// One evaluable lobe per (model, n, source), its coefficients resolved. The list of models, their names and
// what each takes part in are the catalogue's (catalogue.hpp).
#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <variant>

#include "catalogue.hpp"
#include "coeff_source.hpp"
#include "cubic.hpp"
#include "f_comb.hpp"
#include "f_comb_minimax.hpp"
#include "lobe_shape.hpp"

namespace fcomb {

// snake_case name, equal to the GLSL function name: "f_comb", "blinn_phong", ... (the catalogue row's).
constexpr std::string_view to_string(Model m) { return catalogue_entry(m).name; }
std::optional<Model> parse_model(std::string_view s);
// Whether the model takes host-computed coefficients (and so a CoeffSource).
constexpr bool has_coefficients(Model m) { return catalogue_entry(m).sources != 0; }
// Whether `source` applies to `m` at all (paper_fit exists only for F_KUB2 and F_COMB; the minimax F_COMB is
// fcomb's own fit and has `exact` and `per_pixel_fit`; models without coefficients take `exact`).
constexpr bool supports_source(Model m, CoeffSource source) { return catalogue_entry(m).takes_source(source); }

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
  // The head/tail/junction/cut description of a host-coefficient lobe; nullptr for models without coefficients.
  const LobeShape* shape() const { return shape_ ? &*shape_ : nullptr; }

 private:
  Model model_;
  double n_;
  CoeffSource source_;
  std::variant<std::monostate, CubicCoefficients, FcombParameters, MinimaxFcomb> params_;
  std::optional<LobeShape> shape_;
};

}  // namespace fcomb
