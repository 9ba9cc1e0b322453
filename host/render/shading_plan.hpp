// Which specular model and coefficient set every material uses, computed once on the host: only the distinct
// (model, n) pairs the scene needs are solved, and one pipeline is built per distinct model.
#pragma once

#include <optional>
#include <vector>

#include "analysis/error_budget.hpp"
#include "models/coeff_source.hpp"
#include "render/gpu_layout.hpp"
#include "render/scene.hpp"
#include "render/shading_model.hpp"
#include "render/shininess_mapping.hpp"

namespace fcomb::render {

struct ShadingOptions {
  ShadingModel default_model;  // for materials without extras.fcomb.model
  bool force_model = false;    // true: default_model for every material (--model given, compare)
  CoeffSource source = CoeffSource::exact;
  bool fallback_to_exact = false;   // a model without `source` uses exact instead of failing (compare)
  std::optional<double> shininess;  // --shininess: overrides every material
  bool normalize = false;           // --normalize: specular scale (n + 2) / 2
  // --max-error: per material, the cheapest model (by `costs`) whose max abs error at the material's n is within
  // this budget; overrides the models above. Only the pipelines chosen are built.
  std::optional<double> max_error;
  std::vector<ModelCost> costs = default_model_costs();
};

struct ShadingPlan {
  std::vector<CoefficientSet> sets;       // distinct (model, n), in first-use order
  std::vector<uint32_t> material_set;     // per scene material: index into sets
  std::vector<Shininess> shininess;       // per scene material: n and where it came from
  std::vector<ShadingModel> pipelines;    // distinct models, ascending GLSL id: one pipeline each
  std::vector<gpu_layout::Material> gpu;  // per scene material
};

// Throws InputError for an unknown extras.fcomb.model or an out-of-range shininess, fcomb::DomainError for a
// coefficient source the model or n does not support.
ShadingPlan plan_shading(const Scene& scene, const ShadingOptions& options);

}  // namespace fcomb::render
