// What a conformance run checks: each GPU function, its precision, and the double-precision reference it must match.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "models/model.hpp"

namespace fcomb::conform {

enum class Precision { fp32, fp16 };

struct Variant {
  std::string name;  // "f_comb", "f_comb_fit", "f_comb_f16", ...
  int glsl_model;    // FCOMB_MODEL_* passed as the shader's specialization constant
  Precision precision;
  Model reference;   // the C++ model the result is compared with
  bool paper_fit_in_shader = false;  // coefficients computed in the shader from n (paper fits, n clamped to [5, 256])
};

// fp32: every model plus the in-shader fits variant; fp16: the polynomial models.
std::vector<Variant> all_variants(bool with_fp16);
std::optional<Variant> find_variant(const std::string& name, bool with_fp16);

// The reference instance for one shininess value as the GPU sees it (n already rounded to float). Host-computed
// coefficients come from `source`; the in-shader fits variant always uses paper_fit at n clamped to [5, 256].
// Returns nullopt where `source` does not exist at n (e.g. paper fits outside [5, 256]).
std::optional<ModelInstance> reference_instance(const Variant& v, double n, CoeffSource source);

}  // namespace fcomb::conform
