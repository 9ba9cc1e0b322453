#include "conform/variants.hpp"

#include <algorithm>

#include "gpu/lobe_params.hpp"
#include "models/domain.hpp"
#include "models/f_comb_minimax_pp.hpp"

namespace fcomb::conform {

namespace {

Block block_of(const CatalogueEntry& e) {
  return e.is_pieces() ? Block::pieces : e.is_brdf() ? Block::brdf : Block::lobe;
}

// The specialization constant: the GLSL id, except for F_PIECES, whose kernel (evaluate_pieces.comp) selects
// its entry point with it: 0 fcomb_f_pieces, 1 index + fcomb_f_pieces_at from the buffer.
int kernel_selector(const CatalogueEntry& e) {
  if (e.is_pieces()) return e.evaluator == Evaluator::pieces_indexed ? 1 : 0;
  return e.glsl_id;
}

}  // namespace

std::vector<Variant> all_variants(bool with_fp16) {
  std::vector<Variant> v;
  for (const CatalogueEntry& e : kCatalogue) {
    if (!e.has(kConform)) continue;
    const bool in_shader = e.evaluator == Evaluator::lobe_fit_in_shader;
    const bool pp = in_shader && e.in_shader_source() == CoeffSource::per_pixel_fit;
    v.push_back({std::string(e.name), kernel_selector(e), Precision::fp32, e.model, in_shader && !pp, block_of(e), pp});
  }
  if (with_fp16) {
    for (const CatalogueEntry& e : kCatalogue) {
      if (!e.has(kFloat16)) continue;
      v.push_back({std::string(e.name) + "_f16", e.glsl_id, Precision::fp16, e.model, false, block_of(e)});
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
    if (v.minimax_pp_in_shader) {
      return ModelInstance(Model::f_comb_minimax, std::clamp(n, kMinimaxPpMinN, kMinimaxPpMaxN),
                           CoeffSource::per_pixel_fit);
    }
    if (!v.reference) return std::nullopt;  // F_PIECES and the BRDFs have references of their own
    if (!supports_source(*v.reference, source)) source = CoeffSource::exact;
    return ModelInstance(*v.reference, n, source);
  } catch (const DomainError&) {
    return std::nullopt;
  }
}

}  // namespace fcomb::conform
