#include "bench/kernels.hpp"

#include "gpu/lobe_params.hpp"

namespace fcomb::bench {
namespace {

constexpr int kEmpty = 100, kFcombBranch = 101, kFcombBoth = 102, kFcombBothU = 103;  // shaders/bench/bench_models.glsl
constexpr int kPieces = 110, kPiecesIndexed = 111;

}  // namespace

std::vector<Kernel> all_kernels(bool with_fp16) {
  using gpu::glsl_model_id;
  std::vector<Kernel> k = {
      {"empty", kEmpty, false, Model::f_comb, "loop overhead: returns c"},
      {"blinn_phong", glsl_model_id(Model::blinn_phong), false, Model::blinn_phong, "exact pow (the ratio's reference)"},
      {"schlick", glsl_model_id(Model::schlick), false, Model::schlick, ""},
      {"spherical_gaussian", glsl_model_id(Model::spherical_gaussian), false, Model::spherical_gaussian, ""},
      {"f_kv", glsl_model_id(Model::f_kv), false, Model::f_kv, ""},
      {"f_kub", glsl_model_id(Model::f_kub), false, Model::f_kub, ""},
      {"f_kub2", glsl_model_id(Model::f_kub2), false, Model::f_kub2, ""},
      {"f_comb", glsl_model_id(Model::f_comb), false, Model::f_comb, "coefficient select, one Horner (the library's form)"},
      {"f_comb_branch", kFcombBranch, false, Model::f_comb, "if epicenter F_KV else F_KUB2 (the paper's form)"},
      {"f_comb_both", kFcombBoth, false, Model::f_comb, "both sides evaluated (F_KV in c), result selected"},
      {"f_comb_both_u", kFcombBothU, false, Model::f_comb, "both sides evaluated in u, result selected"},
      {"f_comb_fit", gpu::kGlslModelFcombFit, false, Model::f_comb, "coefficients from n in the shader"},
      {"f_comb_minimax", glsl_model_id(Model::f_comb_minimax), false, Model::f_comb_minimax, "fcomb's minimax fit, F_COMB's code"},
      {"f_pieces", kPieces, false, Model::f_kub, "k cubic pieces (1e-3), block in registers, coefficients by selects", true},
      {"f_pieces_indexed", kPiecesIndexed, false, Model::f_kub, "k cubic pieces (1e-3), coeff[i] loaded from the buffer per evaluation", true},
  };
  if (with_fp16) {
    for (Model m : {Model::f_kv, Model::f_kub, Model::f_kub2, Model::f_comb}) {
      k.push_back({std::string(to_string(m)) + "_f16", glsl_model_id(m), true, m, "float16"});
    }
  }
  return k;
}

std::optional<Kernel> find_kernel(const std::string& name) {
  for (const Kernel& k : all_kernels(true)) {
    if (k.name == name) return k;
  }
  return std::nullopt;
}

}  // namespace fcomb::bench
