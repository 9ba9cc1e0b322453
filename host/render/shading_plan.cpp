#include "render/shading_plan.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "render/input_error.hpp"

namespace fcomb::render {

ShadingPlan plan_shading(const Scene& scene, const ShadingOptions& o) {
  ShadingPlan plan;
  for (const Material& m : scene.materials) {
    ShadingModel model = o.default_model;
    if (!o.force_model && m.model) {
      const auto parsed = parse_shading_model(*m.model);
      if (!parsed) {
        throw InputError(fmt::format("material '{}': extras.fcomb.model '{}' is not one of {}", m.name, *m.model,
                                     shading_model_names()));
      }
      model = *parsed;
    }
    const Shininess n = material_shininess(m, o.shininess);
    plan.shininess.push_back(n);
    if (o.max_error) model = *parse_shading_model(to_string(cheapest_within_budget(*o.max_error, n.n, o.costs).model));
    // Exact equality of n is the right key: the same n from two materials gives bit-identical coefficients.
    auto it = std::find_if(plan.sets.begin(), plan.sets.end(),
                           [&](const CoefficientSet& s) { return s.model == model && s.n == n.n; });
    if (it == plan.sets.end()) {
      plan.sets.push_back(make_coefficients(model, n.n, o.source, o.fallback_to_exact));
      it = plan.sets.end() - 1;
    }
    const auto set_index = static_cast<uint32_t>(it - plan.sets.begin());
    plan.material_set.push_back(set_index);
    if (std::find(plan.pipelines.begin(), plan.pipelines.end(), model) == plan.pipelines.end()) {
      plan.pipelines.push_back(model);
    }
    gpu_layout::Material g{};
    g.base_color[0] = m.base_color.r;
    g.base_color[1] = m.base_color.g;
    g.base_color[2] = m.base_color.b;
    const CoefficientSet& set = plan.sets[set_index];
    // Lobes: 1 or (n + 2) / 2; the physically based models: their mirror-configuration match
    // (shading_model.hpp).
    g.base_color[3] = static_cast<float>(o.normalize ? set.specular_scale_normalized : set.specular_scale);
    g.lobe = set.params;
    for (int k = 0; k < 4; ++k) g.brdf[k] = set.brdf_params[static_cast<std::size_t>(k)];
    plan.gpu.push_back(g);
  }
  std::sort(plan.pipelines.begin(), plan.pipelines.end());
  return plan;
}

}  // namespace fcomb::render
