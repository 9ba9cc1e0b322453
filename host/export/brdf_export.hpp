// Disney BRDF Explorer (github.com/wdas/brdf) files for fcomb's polynomial lobes: `fcomb export-brdf`.
//
// Each file has the shininess n as a slider, and its GLSL computes the model's coefficients from n itself, in
// float, the way the host does in double for the chosen source (default `exact`): F_KV needs none; F_KUB and
// F_KUB2 solve their interpolation system (Newton divided differences in u = n (1 - c), nodes from an expm1 series),
// then the tail rule (the cubic's first minimum, by the quadratic formula on p'); F_COMB adds the exact junction (the
// root of F_KV = F_KUB2 nearest the 0.6 level, isolated between the critical points of their difference);
// the minimax F_COMB interpolates fcomb's 32-node table in 1/n, embedded as a const array. The result is the
// same parameter block the library shaders read (FcombLobe, shaders/include/fcomb/lobe.glsl), evaluated with
// the library's formulas. Format rules (shared/notes/brdf-explorer-and-assets.md, section 1): first line
// `analytic`; `float`/`bool` parameters only; no line of the shader may start with `#` (the loader drops such
// lines), so the GLSL uses no preprocessor; float literals only (some drivers reject int-to-float).
// The paper's sources (--source): paper_fit uses the printed power-of-two A2, B2, C2 polynomials; paper_closed_form's
// printed A, B, C are the exact interpolation solve written out (cancelling to nothing in float past n ~ 80), so
// its cubic is the exact one; F_COMB takes the source's junction formula (paper_precise or paper_simplified) unless
// a connect source is named.
//
// The GLSL lives in shaders/export/*.glsl, embedded at build time (cmake/EmbedText.cmake); the build compiles what
// shader_source emits for every model and source as BRDF Explorer does (#version 410 fragment and vertex shaders,
// glslangValidator; host/export/brdf_glsl_check.cpp), so a GLSL error fails the build.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "models/coeff_source.hpp"
#include "models/model.hpp"

namespace fcomb::brdf {

// The models export-brdf writes: f_kv, f_kub, f_kub2, f_comb, f_comb_minimax.
std::span<const Model> exportable_models();
bool is_exportable(Model m);

// Where the coefficients and F_COMB's junction come from; connect applies to F_COMB only (the others ignore it,
// as `fcomb coeffs` does), default default_connect_source(coeffs).
struct Source {
  CoeffSource coeffs = CoeffSource::exact;
  std::optional<ConnectSource> connect;
};

// Throws DomainError unless supports_source(m, source.coeffs).
void require_source(Model m, const Source& source);

// The slider's bounds: n from min_n(m) (1; 5 for the minimax table) up to at most max_n() (10000, the exact
// sources' domain). The shader clamps n into [min_n, 10000] too. With a source: the paper's fits and junction
// formulas hold for n in [5, 256], and min_n / max_n narrow to it.
double min_n(Model m);
inline constexpr double kMaxN = 10000.0;
double min_n(Model m, const Source& source);
double max_n(Model m, const Source& source);

struct ExportOptions {
  double n_default = 80.0;      // the slider's default
  std::optional<double> n_max;  // the slider's upper end, in (min_n, max_n]; default min(1000, max_n)
  Source source;
};

// One entry of the parameters section.
struct Parameter {
  std::string type;  // "float" or "bool"
  std::string name;
  std::string values;  // "1 1000 80" (min max default) or "1" / "0"
};
// Throws DomainError for a model export-brdf cannot write or options out of range.
std::vector<Parameter> parameters(Model m, const ExportOptions& options);

// The GLSL of the shader section: helper functions, then `vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)`.
// Besides BRDF it defines, for tests and for pasting into other shaders (prefix fcomb_bx_, "BRDF Explorer", so
// nothing collides with the library's names, fcomb/brdf.glsl's fcomb_brdf_* included):
//   FcombBxLobe fcomb_bx_lobe(float n)                    the parameter block at n (FcombLobe's layout)
//   float fcomb_bx_lobe_value(float c, FcombBxLobe lobe)  the model at c = N.H
//   float fcomb_bx_specular(float c, float n)             both
//   float fcomb_bx_blinn_phong(float c, float n)          the exact lobe, for show_error
// It reads the parameters as uniforms named as in parameters().
// Throws DomainError for a source the model lacks.
std::string shader_source(Model m, const Source& source = {});

// The whole .brdf file, and its name: fcomb_<model>.brdf for the exact source, fcomb_<model>_<source>.brdf
// otherwise, plus _connect_<connect> for F_COMB with a junction other than its source's default (so files for
// several sources can sit in one folder and be overlaid in the Explorer's plots).
std::string file_text(Model m, const ExportOptions& options);
std::string file_name(Model m, const Source& source = {});

}  // namespace fcomb::brdf
