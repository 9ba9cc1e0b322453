// Which specular model and coefficient set every material uses, computed once on the host: only the distinct
// (model, n) pairs the scene needs are solved, and one pipeline is built per distinct model.
#pragma once

#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "analysis/error_budget.hpp"
#include "models/coeff_source.hpp"
#include "gpu/gpu_layout.hpp"
#include "shading/material_features.hpp"
#include "scene/scene.hpp"
#include "shading/shading_model.hpp"
#include "shading/shininess_mapping.hpp"

namespace fcomb::render {

// How a material's terms are put together (the FCOMB_SHADING specialization constant, shaders/render):
//   paper: the paper's Fig. 8 set-up, Lambert diffuse plus the lobe added unweighted (or times (n + 2) / 2 with
//          --normalize): radiance = E [base N.L + s F(c)] / pi;
//   gltf:  the glTF 2.0 metallic-roughness material, the lobe as the normalised distribution D of a microfacet
//          BRDF: (1 - F)(1 - metallic) base / pi + F D V (shaders/include/fcomb/microfacet.glsl).
// The renderer's library default is paper (the benchmark's and the tests' scenes are measured with it); the fcomb
// render, compare and view commands default to gltf.
enum class ShadingMode : uint32_t { paper = 0, gltf = 1 };
const char* to_string(ShadingMode m);
std::optional<ShadingMode> parse_shading_mode(const std::string& name);

struct ShadingOptions {
  ShadingMode shading = ShadingMode::paper;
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
  // A material whose metallicRoughnessTexture would drive n per pixel, under a model with no per-pixel form
  // (has_per_pixel_shininess): `fallback` shades it with that model instead; `per_pixel`: refuse the scene
  // (InputError); `factor`: keep the model at roughnessFactor's n and ignore the texture's roughness (warned).
  enum class PerPixelRule { fallback, refuse, factor };
  PerPixelRule per_pixel_rule = PerPixelRule::factor;
  std::optional<ShadingModel> per_pixel_fallback;  // the model `fallback` uses
};

// One graphics pipeline: a model, the shader features its draws use (0: shade.frag, no texture set), and culling.
struct DrawVariant {
  ShadingModel model;
  uint32_t features = 0;
  Culling culling = Culling::none;
  ShadingMode shading = ShadingMode::paper;
  auto key() const {
    return std::make_tuple(model.glsl_id, features, static_cast<uint32_t>(culling), static_cast<uint32_t>(shading));
  }
  bool operator==(const DrawVariant& o) const { return key() == o.key(); }
  bool operator<(const DrawVariant& o) const { return key() < o.key(); }
};

struct ShadingPlan {
  ShadingMode shading = ShadingMode::paper;
  std::vector<CoefficientSet> sets;       // distinct (model, n), in first-use order
  std::vector<uint32_t> material_set;     // per scene material: index into sets
  std::vector<Shininess> shininess;       // per scene material: n and where it came from
  std::vector<ShadingModel> pipelines;    // distinct models, ascending GLSL id: one pipeline each
  std::vector<gpu_layout::Material> gpu;  // per scene material
  // Per scene material: whether its metallicRoughnessTexture drives n per pixel (the model has a per-pixel form,
  // material_features.hpp, and neither --shininess nor extras.fcomb.shininess fixes n). Where it does, `shininess`
  // and the set hold the roughnessFactor's n, which the shader replaces.
  std::vector<bool> per_pixel_n;
  // Per scene material: the model asked for where the per-pixel rule replaced it by the fallback, else empty.
  std::vector<std::string> model_replaced;
  // What the plan could not honour (a roughness texture under a model without a per-pixel form, BLEND drawn
  // opaque), for stderr and the render JSON.
  std::vector<std::string> warnings;
  std::vector<DrawVariant> variants;       // distinct, ascending: exactly the pipelines the draws need
  std::vector<uint32_t> instance_variant;  // per scene instance: index into variants
};

// Throws InputError for an unknown extras.fcomb.model, an out-of-range shininess or, in the gltf mode, a model that is
// not a distribution of half vectors (phong's cosine is R.V; cook_torrance and low_abc are whole BRDFs with their
// own Fresnel); fcomb::DomainError for a coefficient source the model or n does not support.
ShadingPlan plan_shading(const Scene& scene, const ShadingOptions& options);

}  // namespace fcomb::render
