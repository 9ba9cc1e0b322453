#include "render/shading_model.hpp"

#include <algorithm>

#include <numbers>

#include "models/domain.hpp"
#include "models/roughness_mapping.hpp"

namespace fcomb::render {

std::vector<ShadingModel> all_shading_models() {
    std::vector<ShadingModel> out;
    for (Model m : kAllModels) out.push_back({std::string(to_string(m)), gpu::glsl_model_id(m), m, false});
    out.push_back({"f_comb_fit", gpu::kGlslModelFcombFit, Model::f_comb, true});
    out.push_back({"cook_torrance", kGlslModelCookTorrance, Model::blinn_phong, false, ShadingModel::Brdf::cook_torrance});
    out.push_back({"low_abc", kGlslModelLowAbc, Model::blinn_phong, false, ShadingModel::Brdf::low_abc});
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
        set.source = CoeffSource::paper_fit;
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
    if (set.model.fit_in_shader) {
        return ModelInstance(Model::f_comb, std::clamp(set.n, kPaperFitMinN, kPaperFitMaxN), CoeffSource::paper_fit);
    }
    return ModelInstance(set.model.reference, set.n, set.source);
}

}  // namespace fcomb::render
