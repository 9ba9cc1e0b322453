#include "conform/variants.hpp"

#include <algorithm>

#include "gpu/lobe_params.hpp"
#include "models/domain.hpp"

namespace fcomb::conform {

std::vector<Variant> all_variants(bool with_fp16) {
  std::vector<Variant> v;
  for (Model m : kAllModels) v.push_back({std::string(to_string(m)), gpu::glsl_model_id(m), Precision::fp32, m});
  v.push_back({"f_comb_fit", gpu::kGlslModelFcombFit, Precision::fp32, Model::f_comb, true});
  // glsl_model: evaluate_pieces.comp's entry point (0 fcomb_f_pieces, 1 index + fcomb_f_pieces_at from the buffer).
  v.push_back({"f_pieces", 0, Precision::fp32, Model::f_kub, false, Block::pieces});
  v.push_back({"f_pieces_indexed", 1, Precision::fp32, Model::f_kub, false, Block::pieces});
  // The physically based BRDFs (not lobes of c): their own kernel, evaluate_brdf.comp, and cosine 4-tuples.
  v.push_back({"cook_torrance", gpu::kGlslModelCookTorrance, Precision::fp32, Model::f_kub, false, Block::brdf});
  v.push_back({"low_abc", gpu::kGlslModelLowAbc, Precision::fp32, Model::f_kub, false, Block::brdf});
  if (with_fp16) {
    for (Model m : {Model::f_kv, Model::f_kub, Model::f_kub2, Model::f_comb, Model::f_comb_minimax}) {
      v.push_back({std::string(to_string(m)) + "_f16", gpu::glsl_model_id(m), Precision::fp16, m});
    }
  }
  return v;
}

std::optional<Variant> find_variant(const std::string& name, bool with_fp16) {
  for (const Variant& v : all_variants(with_fp16)) {
    if (v.name == name) return v;
  }
  return std::nullopt;
}

std::optional<ModelInstance> reference_instance(const Variant& v, double n, CoeffSource source) {
  try {
    if (v.paper_fit_in_shader) {
      return ModelInstance(Model::f_comb, std::clamp(n, kPaperFitMinN, kPaperFitMaxN), CoeffSource::paper_fit);
    }
    if (!supports_source(v.reference, source)) source = CoeffSource::exact;
    return ModelInstance(v.reference, n, source);
  } catch (const DomainError&) {
    return std::nullopt;
  }
}

}  // namespace fcomb::conform
