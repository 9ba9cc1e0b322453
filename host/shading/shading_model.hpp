// The specular models the renderer can use (the catalogue's kRender rows): the lobes of fcomb::Model, the in-shader
// fits f_comb_fit (F_COMB with the paper's power-of-two fits) and f_comb_minimax_pp (the minimax F_COMB's block
// from n), and the two physically based BRDFs of the paper's survey, cook_torrance and low_abc (not lobes of c
// alone, so not in fcomb::Model; fcomb conform checks them with their own kernel, evaluate_brdf.comp); each with
// its GLSL id (the FCOMB_MODEL specialization constant) and how its per-material parameters are made on the host.
//
// The physically based models take the material's shininess n through roughness_mapping.hpp: Beckmann
// alpha^2 = 2 / (n + 2); ABC with C = 2, B matching c^n's half-width, A normalising. F0 = 0.04. Their specular
// scale s (Material.base_color.a; the paper shading mode shades s f(L, V) (N.L) / pi where the lobes shade
// s F(c) / pi) is chosen so that at the mirror configuration L = V = N (G = 1, F = F0, N.H = 1) the term equals
// the Blinn-Phong term it is compared with:
//   unnormalised (default): 1, like c^n's peak:      cook_torrance s = 4 / (F0 D(1)) = 8 pi / ((n + 2) F0),
//                                                    low_abc      s = 1 / (F0 A);
//   --normalize: the normalised distribution's peak, cook_torrance s = 4 pi / F0 (then s f (N.L) / pi = D(1) =
//                (n + 2) / (2 pi), exactly blinn_phong --normalize's peak), low_abc s = pi / F0 (peak A: the ABC lobe
//                carries the same energy in a heavier tail, so its peak is lower than (n + 2) / (2 pi)).
// Away from that configuration the physics shows: Fresnel brightens grazing highlights up to 1/F0 = 25x, G darkens
// them, 1/(N.V) stretches them. Dividing by F0 keeps a white highlight at normal incidence, as Blinn-Phong's is.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gpu/lobe_params.hpp"
#include "models/coeff_source.hpp"
#include "models/model.hpp"

namespace fcomb::render {

struct ShadingModel {
  std::string name;            // CLI and output name: "f_comb", "f_comb_fit", ...
  int glsl_id = 0;             // FCOMB_MODEL_* in shaders/include/fcomb/lobe.glsl
  Model reference;             // the host model whose coefficients (and double reference) it uses
  bool fit_in_shader = false;  // f_comb_fit, f_comb_minimax_pp: only n is passed, the shader derives the rest
  CoeffSource fit_source = CoeffSource::paper_fit;  // what the shader derives it by (fit_in_shader only)
  enum class Brdf { none, cook_torrance, low_abc };
  Brdf brdf = Brdf::none;  // a physically based BRDF (reference is then blinn_phong, the lobe n comes from)

  bool uses_reflection() const { return reference == Model::phong; }  // c = R.V instead of N.H
  bool is_brdf() const { return brdf != Brdf::none; }
  bool operator==(const ShadingModel& o) const { return glsl_id == o.glsl_id; }
  bool operator<(const ShadingModel& o) const { return glsl_id < o.glsl_id; }
};

std::vector<ShadingModel> all_shading_models();
std::optional<ShadingModel> parse_shading_model(std::string_view name);
std::string shading_model_names();  // "blinn_phong, phong, ..." for messages

// The coefficient block for (model, n, source) and the source actually used. Models without coefficients, the
// BRDFs and the in-shader fits ignore `source` (reported as exact, or the fit's own source); a model that lacks
// the requested source throws fcomb::DomainError unless `fallback_to_exact`, which substitutes the exact solve.
// n outside the source's domain throws DomainError.
struct CoefficientSet {
  ShadingModel model;
  double n = 0.0;
  CoeffSource source = CoeffSource::exact;
  gpu::LobeParams params{};                // lobe models (shape.x = n for the BRDFs too)
  std::array<float, 4> brdf_params{};      // BRDFs: cook_torrance (alpha^2, F0, 0, 0), low_abc (A, B, C, F0)
  double specular_scale = 1.0;             // s unnormalised (see the top of this file)
  double specular_scale_normalized = 1.0;  // s with --normalize: (n + 2) / 2 for the lobes
};
CoefficientSet make_coefficients(const ShadingModel& model, double n, CoeffSource source, bool fallback_to_exact);

// The double-precision lobe for the same set (what the GPU approximates), for CPU references in tests. For the
// BRDFs: exact Blinn-Phong at the same n (the lobe they are mapped from; their own references are
// fcomb::cook_torrance and fcomb::low_abc with brdf_params).
ModelInstance reference_instance(const CoefficientSet& set);

// The GLSL ids of the physically based models (gpu/lobe_params.hpp).
using gpu::kGlslModelCookTorrance;
using gpu::kGlslModelLowAbc;
// F0 the renderer uses (the glTF materials carry none).
inline constexpr double kRenderF0 = 0.04;

}  // namespace fcomb::render
