// The specular models the renderer can use: the eight of fcomb::Model plus f_comb_fit (F_COMB with the paper's
// power-of-two fits evaluated in the shader), each with its GLSL id (the FCOMB_MODEL specialization constant) and
// how its per-material coefficient block is made on the host.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gpu/lobe_params.hpp"
#include "models/coeff_source.hpp"
#include "models/model.hpp"

namespace fcomb::render {

struct ShadingModel {
    std::string name;      // CLI and output name: "f_comb", "f_comb_fit", ...
    int glsl_id = 0;       // FCOMB_MODEL_* in shaders/include/fcomb/lobe.glsl
    Model reference;       // the host model whose coefficients (and double reference) it uses
    bool fit_in_shader = false;  // f_comb_fit: only n is passed, the shader derives the rest

    bool uses_reflection() const { return reference == Model::phong; }  // c = R.V instead of N.H
    bool operator==(const ShadingModel& o) const { return glsl_id == o.glsl_id; }
    bool operator<(const ShadingModel& o) const { return glsl_id < o.glsl_id; }
};

std::vector<ShadingModel> all_shading_models();
std::optional<ShadingModel> parse_shading_model(std::string_view name);
std::string shading_model_names();  // "blinn_phong, phong, ..." for messages

// The coefficient block for (model, n, source) and the source actually used. Models without coefficients, and
// f_comb_fit, ignore `source` (reported as exact / paper_fit); a model that lacks the requested source throws
// fcomb::DomainError unless `fallback_to_exact`, which substitutes the exact solve. n outside the source's domain
// throws DomainError.
struct CoefficientSet {
    ShadingModel model;
    double n = 0.0;
    CoeffSource source = CoeffSource::exact;
    gpu::LobeParams params{};
};
CoefficientSet make_coefficients(const ShadingModel& model, double n, CoeffSource source, bool fallback_to_exact);

// The double-precision lobe for the same set (what the GPU approximates), for CPU references in tests.
ModelInstance reference_instance(const CoefficientSet& set);

}  // namespace fcomb::render
