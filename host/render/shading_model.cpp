#include "render/shading_model.hpp"

#include <algorithm>

#include "models/domain.hpp"

namespace fcomb::render {

std::vector<ShadingModel> all_shading_models() {
    std::vector<ShadingModel> out;
    for (Model m : kAllModels) out.push_back({std::string(to_string(m)), gpu::glsl_model_id(m), m, false});
    out.push_back({"f_comb_fit", gpu::kGlslModelFcombFit, Model::f_comb, true});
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
    if (set.model.fit_in_shader) {
        return ModelInstance(Model::f_comb, std::clamp(set.n, kPaperFitMinN, kPaperFitMaxN), CoeffSource::paper_fit);
    }
    return ModelInstance(set.model.reference, set.n, set.source);
}

}  // namespace fcomb::render
