#include "bench/kernels.hpp"

#include <stdexcept>
#include <string>

#include "gpu/lobe_params.hpp"
#include "models/roughness_mapping.hpp"

namespace fcomb::bench {
namespace {

// Formulations that exist only in the benchmark: other spellings of a catalogue row's function, timed beside it
// (shaders/bench/bench_models.glsl's FCOMB_BENCH_* ids). Each is listed right after the row it spells.
struct Formulation {
  std::string_view name, of, label, note;
  int model_id;
  // Not the row's function (part of it put back to a builtin), or its function in a spelling that loses float32
  // accuracy (the c forms): no error of its own is claimed.
  bool probe = false;
};
// clang-format off
constexpr Formulation kFormulations[] = {
    {"fast_pow_builtin_exp2", "fast_pow", "fast pow (builtin exp2, probe)", "a probe: the fitted log2, the builtin exp2 (not fast_pow's error)", 128, true},
    {"fast_pow_builtin_log2", "fast_pow", "fast pow (builtin log2, probe)", "a probe: the builtin log2, the fitted exp2 (not fast_pow's error)", 129, true},
    {"f_kub_t",       "f_kub",  "F_KUB (t, n folded)",       "b0 + t (n b1 + t (n^2 b2 + t n^3 b3)), cut at u_tail / n", 130},
    {"f_kub_c",       "f_kub",  "F_KUB (c form, unstable)",  "a probe: the cubic expanded in c, d_k ~ n^3 b_k, cancels near c = 1 (no error claimed)", 136, true},
    {"f_kub2_t",      "f_kub2", "F_KUB2 (t, n folded)",      "as f_kub_t, on F_KUB2's block",                     135},
    {"f_kub2_c",      "f_kub2", "F_KUB2 (c form, unstable)", "a probe: as f_kub_c on F_KUB2's block, the paper's form (no error claimed)", 137, true},
    {"f_kv_folded",   "f_kv",   "F_KV (0.786 n folded)",     "c (1 - k (1 - c)), k = 0.786 n per material",       131},
    {"spherical_gaussian_exp2", "spherical_gaussian", "sph. Gaussian (exp2)", "exp2(m (1 - c)), m = -n log2(e) per material", 132},
    {"f_comb_branch", "f_comb", "F_COMB (branch)",           "if epicenter F_KV else F_KUB2 (the paper's form)",  101},
    {"f_comb_both",   "f_comb", "F_COMB (both sides)",       "both sides evaluated (F_KV in c), result selected", 102},
    {"f_comb_both_u", "f_comb", "F_COMB (both sides, u)",    "both sides evaluated in u, result selected",        103},
    {"schlick_u_form",  "schlick", "Schlick (u form, before)", "c / (n (1 - c) + c): the library's form until issue 14", 122},
    {"schlick_printed", "schlick", "Schlick (as printed)",     "c / (n - n c + c): cancels near c = 1",             105},
    {"schlick_n_form",  "schlick", "Schlick (n + c (1 - n))",  "c / (n + c (1 - n)): cancels near c = 1",           106},
    {"schlick_fma",     "schlick", "Schlick (fma)",            "c / fma(n, 1 - c, c)",                              107},
    {"schlick_rcp",     "schlick", "Schlick (reciprocal)",     "c * (1 / (n (1 - c) + c))",                         108},
    {"schlick_swapped", "schlick", "Schlick (c + n (1 - c))",  "c / (c + n (1 - c)): the library's roundings",      109},
    {"schlick_t_clamped", "schlick", "Schlick (t clamped)",  "t = sat(1 - c): (1 - t) / (n t + 1 - t)",           120},
    {"schlick_unclamped", "schlick", "Schlick (no clamp, probe)", "a probe: no cosine clamp (not a usable lobe)",  121},
    {"f_comb_t",      "f_comb", "F_COMB (t clamped)",        "u = n max(1 - c, 0): the clamp on t, before the multiply", 123},
    {"f_comb_select", "f_comb", "F_COMB (two-cubic select)", "two-cubic coefficient select, one Horner: the library's form before issue 14", 124},
    {"f_comb_cq_both", "f_comb", "F_COMB (c q(u), both)",    "c q(u), both quotients evaluated, the product selected", 125},
    {"f_comb_t_folded", "f_comb", "F_COMB (t, n folded)",  "c q in t: (1, -0.786 n, 0) or (q0, n q1, n^2 q2), cuts at u / n", 133},
    {"f_comb_minimax_both", "f_comb_minimax", "F_COMB minimax (both sides)", "both polynomials evaluated, the value selected", 126},
    {"f_comb_minimax_select", "f_comb_minimax", "F_COMB minimax (two-cubic select)", "two-cubic select over the whole block: the library's form before issue 14", 127},
    {"f_comb_minimax_pp_both", "f_comb_minimax_pp", "F_COMB minimax per pixel (both)", "both segments' Horners in 1/n, results selected", 104},
    {"f_comb_minimax_pp_one_segment", "f_comb_minimax_pp", "F_COMB minimax per pixel (one segment, probe)", "a probe: the n >= 3 segment for every n, no select (wrong for n < 3)", 134, true},
};
// clang-format on

Kernel kernel_of(const CatalogueEntry& e, bool fp16) {
  Kernel k;
  k.name = std::string(e.name) + (fp16 ? "_f16" : "");
  k.model_id = e.glsl_id;
  k.fp16 = fp16;
  k.coefficients = e.model.value_or(Model::blinn_phong);  // the BRDFs' and F_PIECES' blocks are their own
  k.note = fp16 ? "float16" : e.note;
  k.pieces = e.is_pieces();
  k.brdf = e.is_brdf();
  k.block_in_shader = e.evaluator == Evaluator::lobe_fit_in_shader;
  k.label = std::string(e.label) + (fp16 ? " fp16" : "");
  return k;
}

}  // namespace

std::vector<Kernel> all_kernels(bool with_fp16) {
  std::vector<Kernel> k(1);
  k[0].name = k[0].label = "empty";
  k[0].model_id = kEmptyKernelId;
  k[0].coefficients = Model::f_comb;
  k[0].note = "loop overhead: returns c";
  for (const CatalogueEntry& e : kCatalogue) {
    if (!e.has(kBench)) continue;
    k.push_back(kernel_of(e, false));
    for (const Formulation& f : kFormulations) {
      if (f.of != e.name) continue;
      Kernel alt = kernel_of(e, false);
      alt.name = f.name;
      alt.model_id = f.model_id;
      alt.note = f.note;
      alt.label = f.label;
      if (!f.probe) alt.same_function_as = std::string(e.name);
      alt.probe = f.probe;
      k.push_back(std::move(alt));
    }
  }
  if (with_fp16) {
    for (const CatalogueEntry& e : kCatalogue) {
      if (e.has(kBench) && e.has(kFloat16)) k.push_back(kernel_of(e, true));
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
