// What a conformance run checks: each GPU function, its precision, and the double-precision reference it must match.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "models/model.hpp"

namespace fcomb::conform {

enum class Precision { fp32, fp16 };

// The parameter block a variant's kernel reads: FcombLobe (evaluate*.comp, every model in fcomb_specular) or
// FcombPieces (evaluate_pieces.comp, F_PIECES, which has its own block and no Model of its own), or brdf
// (evaluate_brdf.comp: Cook-Torrance and Low ABC, FcombLobe's cubic holding (alpha^2, F0) or (A, B, C, F0), inputs
// the cosine 4-tuples (N.L, N.V, N.H, V.H) of conform::brdf_tuples instead of single cosines).
enum class Block { lobe, pieces, brdf };
// Variants are the catalogue's kConform rows (fp32) and kFloat16 rows (fp16, named <name>_f16), in its order.

// F_PIECES' conformance fits: fit_cubic_pieces at this target for each grid n.
inline constexpr double kPiecesConformTarget = 1e-3;

struct Variant {
  std::string name;  // "f_comb", "f_comb_fit", "f_comb_f16", ...
  int glsl_model;    // FCOMB_MODEL_* passed as the shader's specialization constant (Block::pieces: the entry point)
  Precision precision;
  std::optional<Model> reference;    // the C++ lobe the result is compared with; none for Block::pieces (the
                                     // reference is the F_PIECES fit, fcomb::cubic_pieces) and Block::brdf
                                     // (fcomb::cook_torrance or fcomb::low_abc by glsl_model)
  bool paper_fit_in_shader = false;  // coefficients computed in the shader from n (paper fits, n clamped to [5, 256])
  Block block = Block::lobe;
  bool minimax_pp_in_shader = false;  // the minimax F_COMB block computed in the shader from n (per_pixel_fit)
};

// fp32: every model plus the in-shader fits variant, f_pieces and the two BRDFs; fp16: the polynomial models but
// F_PIECES.
std::vector<Variant> all_variants(bool with_fp16);
std::optional<Variant> find_variant(const std::string& name, bool with_fp16);

// The reference instance for one shininess value as the GPU sees it (n already rounded to float). Host-computed
// coefficients come from `source`; the in-shader fits variant always uses paper_fit at n clamped to [5, 256].
// Returns nullopt where `source` does not exist at n (e.g. paper fits outside [5, 256]).
std::optional<ModelInstance> reference_instance(const Variant& v, double n, CoeffSource source);

}  // namespace fcomb::conform
