#include "shading/shading_model.hpp"

#include <algorithm>

#include <numbers>

#include "models/domain.hpp"
#include "models/f_comb_minimax_pp.hpp"
#include "models/roughness_mapping.hpp"

namespace fcomb::render {

std::vector<ShadingModel> all_shading_models() {
  std::vector<ShadingModel> out;
  for (const CatalogueEntry& e : kCatalogue) {
    if (!e.has(kRender)) continue;
    ShadingModel m{std::string(e.name), e.glsl_id, e.model.value_or(Model::blinn_phong),
                   e.evaluator == Evaluator::lobe_fit_in_shader};
    if (m.fit_in_shader) m.fit_source = e.in_shader_source();
    // The BRDFs take their n from the material's lobe, so their reference is exact Blinn-Phong at that n.
    if (e.evaluator == Evaluator::cook_torrance) m.brdf = ShadingModel::Brdf::cook_torrance;
    if (e.evaluator == Evaluator::low_abc) m.brdf = ShadingModel::Brdf::low_abc;
    out.push_back(std::move(m));
  }
  return out;
}

std::optional<ShadingModel> parse_shading_model(std::string_view name) {
  for (const ShadingModel& m : all_shading_models()) {
    if (m.name == name) return m;
  }
  return std::nullopt;
}

std::string shading_model_names() {
  std::string out;
  for (const ShadingModel& m : all_shading_models()) out += (out.empty() ? "" : ", ") + m.name;
  return out;
}

CoefficientSet make_coefficients(const ShadingModel& model, double n, CoeffSource source, bool fallback_to_exact) {
  CoefficientSet set{model, n, source, {}};
  set.specular_scale_normalized = (n + 2.0) / 2.0;
  if (model.is_brdf()) {
    // n -> roughness on the host (roughness_mapping.hpp); `source` does not apply.
    require_shininess(n, kMinShininess, kMaxShininess, "shininess");
    set.source = CoeffSource::exact;
    set.params.shape[0] = static_cast<float>(n);
    const double f0 = kRenderF0;
    if (model.brdf == ShadingModel::Brdf::cook_torrance) {
      const CookTorranceParams p = cook_torrance_from_shininess(n, f0);
      set.brdf_params = {static_cast<float>(p.alpha2), static_cast<float>(p.f0), 0.0f, 0.0f};
      set.specular_scale = 4.0 / (f0 * d_beckmann(1.0, p.alpha2));
      set.specular_scale_normalized = 4.0 * std::numbers::pi / f0;
    } else {
      const AbcParams p = low_abc_from_shininess(n, kDefaultAbcC, f0);
      set.brdf_params = {static_cast<float>(p.a), static_cast<float>(p.b), static_cast<float>(p.c),
                         static_cast<float>(p.f0)};
      set.specular_scale = 1.0 / (f0 * p.a);
      set.specular_scale_normalized = std::numbers::pi / f0;
    }
    return set;
  }
  if (model.fit_in_shader) {
    // The shader clamps n into the fits' range itself; only shape.x = n is read.
    require_shininess(n, kMinShininess, kMaxShininess, "shininess");
    set.source = model.fit_source;
    set.params.shape[0] = static_cast<float>(n);
    return set;
  }
  if (!has_coefficients(model.reference)) {
    set.source = CoeffSource::exact;
  } else if (!supports_source(model.reference, source)) {
    if (!fallback_to_exact) {
      throw DomainError(std::string(model.name) + " has no " + std::string(to_string(source)) + " coefficients");
    }
    set.source = CoeffSource::exact;
  }
  set.params = gpu::lobe_params(ModelInstance(model.reference, n, set.source));
  return set;
}

ModelInstance reference_instance(const CoefficientSet& set) {
  if (set.model.is_brdf()) return ModelInstance(Model::blinn_phong, set.n);
  if (set.model.fit_in_shader && set.model.fit_source == CoeffSource::per_pixel_fit) {
    return ModelInstance(set.model.reference, std::clamp(set.n, kMinimaxPpMinN, kMinimaxPpMaxN),
                         CoeffSource::per_pixel_fit);
  }
  if (set.model.fit_in_shader) {
    return ModelInstance(Model::f_comb, std::clamp(set.n, kPaperFitMinN, kPaperFitMaxN), CoeffSource::paper_fit);
  }
  return ModelInstance(set.model.reference, set.n, set.source);
}

}  // namespace fcomb::render
