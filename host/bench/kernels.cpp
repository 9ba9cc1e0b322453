#include "bench/kernels.hpp"

#include <stdexcept>
#include <string>

#include "gpu/lobe_params.hpp"
#include "models/roughness_mapping.hpp"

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
      {"cook_torrance", gpu::kGlslModelCookTorrance, false, Model::blinn_phong,
       "physically based: Beckmann D, Schlick F, Cook-Torrance G, from 4 cosines (3 of them c times a factor)", false, true},
      {"low_abc", gpu::kGlslModelLowAbc, false, Model::blinn_phong,
       "physically based: Löw ABC S, Schlick F, Cook-Torrance G, from 4 cosines (3 of them c times a factor)", false, true},
  };
  if (with_fp16) {
    for (Model m : {Model::f_kv, Model::f_kub, Model::f_kub2, Model::f_comb}) {
      k.push_back({std::string(to_string(m)) + "_f16", glsl_model_id(m), true, m, "float16"});
    }
  }
  return k;
}

gpu::LobeParams brdf_bench_block(int model_id, double n) {
  gpu::LobeParams b{};
  b.shape[0] = static_cast<float>(n);
  for (int i = 0; i < 3; ++i) b.epicenter[i] = kBrdfBenchFactors[i];
  if (model_id == gpu::kGlslModelCookTorrance) {
    const CookTorranceParams p = cook_torrance_from_shininess(n);
    b.cubic[0] = static_cast<float>(p.alpha2);
    b.cubic[1] = static_cast<float>(p.f0);
  } else if (model_id == gpu::kGlslModelLowAbc) {
    const AbcParams p = low_abc_from_shininess(n);
    b.cubic[0] = static_cast<float>(p.a);
    b.cubic[1] = static_cast<float>(p.b);
    b.cubic[2] = static_cast<float>(p.c);
    b.cubic[3] = static_cast<float>(p.f0);
  } else {
    throw std::invalid_argument("brdf_bench_block: model id " + std::to_string(model_id) + " is not a BRDF");
  }
  return b;
}

double brdf_bench_reference(int model_id, float c, const gpu::LobeParams& b) {
  // The shader's cosines are float products; round them the same way.
  const BrdfCosines k{static_cast<float>(c * b.epicenter[0]), static_cast<float>(c * b.epicenter[1]), c,
                      static_cast<float>(c * b.epicenter[2])};
  if (model_id == gpu::kGlslModelCookTorrance) {
    CookTorranceParams p;
    p.alpha2 = b.cubic[0];
    p.f0 = b.cubic[1];
    return cook_torrance(k, p);
  }
  if (model_id == gpu::kGlslModelLowAbc) {
    AbcParams p;
    p.a = b.cubic[0];
    p.b = b.cubic[1];
    p.c = b.cubic[2];
    p.f0 = b.cubic[3];
    return low_abc(k, p);
  }
  throw std::invalid_argument("brdf_bench_reference: model id " + std::to_string(model_id) + " is not a BRDF");
}

std::optional<Kernel> find_kernel(const std::string& name) {
  for (const Kernel& k : all_kernels(true)) {
    if (k.name == name) return k;
  }
  return std::nullopt;
}

}  // namespace fcomb::bench
