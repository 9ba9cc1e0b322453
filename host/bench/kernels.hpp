// The benchmark's kernels: every model, F_COMB's alternative forms, the float16 path and the empty baseline.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "models/model.hpp"

namespace fcomb::bench {

struct Kernel {
  std::string name;     // "f_comb", "f_comb_branch", "f_kub_f16", "empty", ...
  int model_id;         // FCOMB_MODEL_* or FCOMB_BENCH_* (shaders/bench/bench_models.glsl)
  bool fp16 = false;
  Model coefficients;   // whose host coefficients the kernel reads (any, for models that take only n)
  std::string note;     // what the row means
  bool pieces = false;  // F_PIECES: reads an FcombPieces block (throughput_pieces.comp) fitted at 1e-3
};

// "empty" first (the loop-overhead baseline), then "blinn_phong" (the reference for ratios), then the rest.
// Phong is the same function as Blinn-Phong on another cosine, so it is not benchmarked separately.
std::vector<Kernel> all_kernels(bool with_fp16);
std::optional<Kernel> find_kernel(const std::string& name);

}  // namespace fcomb::bench
