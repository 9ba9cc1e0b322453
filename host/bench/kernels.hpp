// The benchmark's kernels: every model, F_COMB's alternative forms, the float16 path and the empty baseline.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gpu/lobe_params.hpp"
#include "models/model.hpp"

namespace fcomb::bench {

// FCOMB_BENCH_EMPTY (shaders/bench/bench_models.glsl): the loop-overhead kernel's id. Not a library model, so
// fcomb_specular returns 0 for it: the fragment bench's no-specular floor uses it too.
inline constexpr int kEmptyKernelId = 100;

struct Kernel {
  std::string name;  // "f_comb", "f_comb_branch", "f_kub_f16", "empty", ...
  int model_id = 0;  // FCOMB_MODEL_* or FCOMB_BENCH_* (shaders/bench/bench_models.glsl)
  bool fp16 = false;
  Model coefficients =
      Model::blinn_phong;        // whose host coefficients the kernel reads (any, for models that take only n)
  std::string note;              // what the row means
  bool pieces = false;           // F_PIECES: reads an FcombPieces block (throughput_pieces.comp) fitted at 1e-3
  bool brdf = false;             // Cook-Torrance / Löw ABC: a BRDF of four cosines (brdf_bench_block), not a lobe of c
  std::string label;             // for tables and plots (the catalogue's, "fp16" appended)
  std::string same_function_as;  // a formulation of that row's function: its error is that row's
  // The block is computed in the shader from n (Evaluator::lobe_fit_in_shader): with the material's uniform n in
  // the throughput kernel LLVM computes it once, so that row times the lobe alone (the per-pixel table has both).
  bool block_in_shader = false;
  // A probe: part of the row's function put back to a driver builtin (the fast pow's halves), so not the row's
  // function; it computes c^n within the row's error bound, not to its rounding.
  bool probe = false;
};

// The factors that make the BRDF kernels' N.L, N.V, V.H from c (shaders/bench/bench_models.glsl): N.H = c,
// N.L = 0.97 c, N.V = 0.95 c, V.H = 0.99 c — a configuration near the mirror one, where the highlight is.
inline constexpr float kBrdfBenchFactors[3] = {0.97f, 0.95f, 0.99f};

// The block a BRDF kernel reads at shininess n, on the renderer's mapping (roughness_mapping.hpp, F0 = 0.04):
// cubic = (alpha^2, F0, 0, 0) for Cook-Torrance, (A, B, C, F0) for Löw ABC; epicenter.xyz = kBrdfBenchFactors;
// shape.x = n. model_id is gpu::kGlslModelCookTorrance or kGlslModelLowAbc (std::invalid_argument otherwise).
gpu::LobeParams brdf_bench_block(int model_id, double n);
// What that kernel computes for one c, in double from the block's float values (the smoke test's reference).
double brdf_bench_reference(int model_id, float c, const gpu::LobeParams& block);

// "empty" first (the loop-overhead baseline), then the catalogue's kBench rows in its order ("blinn_phong" first,
// the reference for ratios), each followed by the benchmark's own formulations of it, then the float16 rows.
// Phong is the same function as Blinn-Phong on another cosine, so it is not benchmarked separately.
std::vector<Kernel> all_kernels(bool with_fp16);
std::optional<Kernel> find_kernel(const std::string& name);

}  // namespace fcomb::bench
