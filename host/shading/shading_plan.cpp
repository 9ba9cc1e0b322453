#include "shading/shading_plan.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "scene/input_error.hpp"
#include "shading/material_features.hpp"

namespace fcomb::render {

const char* to_string(ShadingMode m) { return m == ShadingMode::gltf ? "gltf" : "paper"; }

std::optional<ShadingMode> parse_shading_mode(const std::string& name) {
  if (name == "gltf") return ShadingMode::gltf;
  if (name == "paper") return ShadingMode::paper;
  return std::nullopt;
}

ShadingPlan plan_shading(const Scene& scene, const ShadingOptions& o) {
  ShadingPlan plan;
  plan.shading = o.shading;
  const bool gltf = o.shading == ShadingMode::gltf;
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
    std::string replaced;
    if (m.metallic_roughness_texture && n.origin == ShininessOrigin::roughness && !has_per_pixel_shininess(model) &&
        !model.is_brdf()) {
      if (o.per_pixel_rule == ShadingOptions::PerPixelRule::refuse) {
        throw InputError(fmt::format(
            "material '{}': {} has no per-pixel form for its metallicRoughnessTexture (choose a model that has one, "
            "or --per-pixel-fallback MODEL or factor)",
            m.name, model.name));
      }
      if (o.per_pixel_rule == ShadingOptions::PerPixelRule::fallback && o.per_pixel_fallback) {
        replaced = model.name;
        plan.warnings.push_back(
            fmt::format("material '{}': {} has no per-pixel form; its roughness texture is shaded "
                        "with {} (--per-pixel-fallback)",
                        m.name, model.name, o.per_pixel_fallback->name));
        model = *o.per_pixel_fallback;
      }
    }
    plan.model_replaced.push_back(replaced);
    if (o.max_error) {
      const BudgetChoice choice = cheapest_within_budget(*o.max_error, n.n, o.costs);
      if (!choice.within_budget) {
        plan.warnings.push_back(fmt::format(
            "material '{}': no model meets --max-error {:g} at n = {:g} on the measured GPU (the most accurate, {}, "
            "errs by {:.2g} there); using it",
            m.name, *o.max_error, n.n, to_string(choice.model), choice.max_error));
      }
      model = *parse_shading_model(to_string(choice.model));
    }
    if (gltf && (model.is_brdf() || model.reference == Model::phong)) {
      throw InputError(fmt::format(
          "material '{}': {} is not a distribution of half vectors ({}), so it cannot be the glTF material's D term: "
          "render it with --shading paper",
          m.name, model.name, model.is_brdf() ? "a whole BRDF with its own Fresnel" : "its cosine is R.V"));
    }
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
    g.emissive[0] = m.emissive.r;
    g.emissive[1] = m.emissive.g;
    g.emissive[2] = m.emissive.b;
    g.emissive[3] = m.alpha_cutoff;
    g.factors[0] = m.alpha;
    g.factors[1] = static_cast<float>(m.roughness);
    g.factors[2] = m.normal_texture ? m.normal_texture->scale : 1.0f;
    g.factors[3] = m.occlusion_texture ? m.occlusion_texture->scale : 1.0f;
    g.flags[0] = o.normalize ? 1u : 0u;
    g.pbr[0] = static_cast<float>(m.metallic);
    g.flags[2] = m.unlit && gltf ? 1u : 0u;
    if (m.unlit && !gltf) {
      plan.warnings.push_back(
          fmt::format("material '{}': KHR_materials_unlit is honoured with --shading gltf only: lit here", m.name));
    }
    const std::optional<TextureRef>* refs[gpu_layout::kTextureSlots] = {
        &m.base_color_texture, &m.metallic_roughness_texture, &m.normal_texture, &m.emissive_texture,
        &m.occlusion_texture};
    for (uint32_t s = 0; s < gpu_layout::kTextureSlots; ++s) {
      const TextureRef r = refs[s]->value_or(TextureRef{});
      g.uv[s] = {{r.transform.row0.x, r.transform.row0.y, r.transform.row0.z, static_cast<float>(r.texcoord)},
                 {r.transform.row1.x, r.transform.row1.y, r.transform.row1.z, 0.0f}};
    }
    plan.gpu.push_back(g);
    bool per_pixel = false;
    if (m.metallic_roughness_texture) {
      if (n.origin != ShininessOrigin::roughness) {
        plan.warnings.push_back(fmt::format("material '{}': n = {} from {} overrides its metallicRoughnessTexture",
                                            m.name, n.n, to_string(n.origin)));
      } else if (!has_per_pixel_shininess(model)) {
        plan.warnings.push_back(fmt::format(
            "material '{}': {} has no per-pixel form, so its highlight uses roughnessFactor's n = {} and ignores "
            "the metallicRoughnessTexture",
            m.name, model.name, n.n));
      } else {
        per_pixel = true;
      }
    }
    plan.per_pixel_n.push_back(per_pixel);
    if (m.alpha_mode == AlphaMode::blend) {
      plan.warnings.push_back(fmt::format("material '{}': alphaMode BLEND is drawn opaque", m.name));
    }
  }
  std::sort(plan.pipelines.begin(), plan.pipelines.end());
  std::vector<DrawVariant> per_instance;
  for (const DrawInstance& d : scene.instances) {
    const Material& m = scene.materials[d.material];
    DrawVariant v{plan.sets[plan.material_set[d.material]].model,
                  draw_features(m, plan.per_pixel_n[d.material], gltf, scene.primitives[d.primitive]),
                  draw_culling(m, glm::determinant(glm::dmat3(d.world)) < 0.0), o.shading};
    per_instance.push_back(v);
    const MeshPrimitive& prim = scene.primitives[d.primitive];
    for (const std::optional<TextureRef>* r : {&m.base_color_texture, &m.metallic_roughness_texture, &m.normal_texture,
                                               &m.emissive_texture, &m.occlusion_texture}) {
      if (*r && prim.texcoords[(*r)->texcoord].empty()) {
        const std::string w = fmt::format(
            "{}: material '{}' uses TEXCOORD_{}, which the primitive lacks: its "
            "textures are sampled at uv (0, 0)",
            prim.name, m.name, (*r)->texcoord);
        if (std::find(plan.warnings.begin(), plan.warnings.end(), w) == plan.warnings.end()) plan.warnings.push_back(w);
      }
    }
    if (std::find(plan.variants.begin(), plan.variants.end(), v) == plan.variants.end()) plan.variants.push_back(v);
  }
  std::sort(plan.variants.begin(), plan.variants.end());
  for (const DrawVariant& v : per_instance) {
    plan.instance_variant.push_back(
        static_cast<uint32_t>(std::find(plan.variants.begin(), plan.variants.end(), v) - plan.variants.begin()));
  }
  return plan;
}

}  // namespace fcomb::render
