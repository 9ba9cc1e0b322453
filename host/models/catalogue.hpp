// The catalogue: every specular function fcomb ships, one row each. The renderer's model list, the conformance
// variants, the benchmark kernels, the error-budget candidates, the BRDF Explorer export, the report's labels and
// CMake's op-count ids are all derived from this table: a new model is one row here and its own files, plus the
// switches and lists docs/adding-a-model.md names.
//
// A row's GLSL id is the FCOMB_MODEL_* (or, for benchmark-only kernels, FCOMB_BENCH_*) #define of the same name
// in shaders/; tests/glsl/glsl_ids_test.cpp checks both directions, and CMake reads the op-count ids from those
// #defines (cmake/GlslModelIds.cmake), so neither side can drift silently.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

#include "coeff_source.hpp"

namespace fcomb {

// The lobes of c with a double-precision reference (ModelInstance). The order is the catalogue's lobe rows'.
enum class Model {
  blinn_phong,
  phong,
  schlick,
  spherical_gaussian,
  f_kv,
  f_kub,
  f_kub2,
  f_comb,
  f_comb_minimax,
  fast_pow,
};

// How a row is evaluated on the GPU, which decides the parameter block and the CPU reference.
enum class Evaluator {
  lobe,                // a Model with host coefficients (or none) in FcombLobe
  lobe_fit_in_shader,  // a Model whose coefficients the shader derives from n (FcombLobe.shape.x only)
  pieces,              // F_PIECES, FcombPieces block, coefficients selected in registers
  pieces_indexed,      // F_PIECES, coeff[i] loaded from the buffer per evaluation
  cook_torrance,       // physically based BRDFs of four cosines (not lobes of c)
  low_abc,
};

// Which consumers a row takes part in.
enum Use : unsigned {
  kRender = 1u << 0,      // fcomb render / compare / view
  kConform = 1u << 1,     // fcomb conform (fp32)
  kBench = 1u << 2,       // fcomb bench's throughput and op counts
  kFloat16 = 1u << 3,     // a float16 variant in conform and bench
  kBudget = 1u << 4,      // an error-budget candidate (fcomb analyze's cheapest-within-budget table)
  kExportable = 1u << 5,  // fcomb export-brdf
};

// Host coefficient sources a row has, as a bit set of CoeffSource; 0: the row takes no host coefficients.
inline constexpr unsigned source_bit(CoeffSource s) { return 1u << static_cast<unsigned>(s); }
inline constexpr unsigned kExactOnly = source_bit(CoeffSource::exact);
inline constexpr unsigned kAllSources =
    kExactOnly | source_bit(CoeffSource::paper_closed_form) | source_bit(CoeffSource::paper_fit);

struct CatalogueEntry {
  std::string_view name;   // CLI and output name, the GLSL function's suffix: fcomb_<name>
  std::string_view label;  // for tables and plots
  int glsl_id;             // FCOMB_MODEL_<NAME> (or FCOMB_BENCH_<NAME>) in shaders/
  Evaluator evaluator;
  std::optional<Model> model;  // the lobe it is (lobe, lobe_fit_in_shader); nullopt for pieces and the BRDFs
  unsigned sources;            // host coefficient sources (bit set), 0 for none
  unsigned uses;               // Use bits
  std::string_view note;       // one line for the benchmark's table: what the row's formulation is

  constexpr bool has(Use u) const { return (uses & u) != 0; }
  constexpr bool is_lobe() const { return evaluator == Evaluator::lobe; }
  constexpr bool is_brdf() const { return evaluator == Evaluator::cook_torrance || evaluator == Evaluator::low_abc; }
  constexpr bool is_pieces() const { return evaluator == Evaluator::pieces || evaluator == Evaluator::pieces_indexed; }
  // A lobe_fit_in_shader row's one source: what the shader computes its block from.
  constexpr CoeffSource in_shader_source() const {
    return (sources & source_bit(CoeffSource::per_pixel_fit)) != 0 ? CoeffSource::per_pixel_fit
                                                                   : CoeffSource::paper_fit;
  }
  constexpr bool takes_source(CoeffSource s) const {
    return sources == 0 ? s == CoeffSource::exact : (sources & source_bit(s)) != 0;
  }
};

// clang-format off
inline constexpr std::array kCatalogue{
  //            name                  label                     id  evaluator                       model                        sources                                   uses
  CatalogueEntry{"blinn_phong",        "pow (exact)",             0, Evaluator::lobe,               Model::blinn_phong,          0,           kRender | kConform | kBench | kBudget, "exact pow (the ratio's reference)"},
  CatalogueEntry{"phong",              "Phong",                   1, Evaluator::lobe,               Model::phong,                0,           kRender | kConform, ""},
  CatalogueEntry{"schlick",            "Schlick",                 2, Evaluator::lobe,               Model::schlick,              0,           kRender | kConform | kBench | kBudget, ""},
  CatalogueEntry{"spherical_gaussian", "sph. Gaussian",           3, Evaluator::lobe,               Model::spherical_gaussian,   0,           kRender | kConform | kBench | kBudget, ""},
  CatalogueEntry{"f_kv",               "F_KV",                    4, Evaluator::lobe,               Model::f_kv,                 0,           kRender | kConform | kBench | kFloat16 | kBudget | kExportable, ""},
  CatalogueEntry{"f_kub",              "F_KUB",                   5, Evaluator::lobe,               Model::f_kub,                kAllSources & ~source_bit(CoeffSource::paper_fit),
                                                                                                                                             kRender | kConform | kBench | kFloat16 | kBudget | kExportable, ""},
  CatalogueEntry{"f_kub2",             "F_KUB2",                  6, Evaluator::lobe,               Model::f_kub2,               kAllSources, kRender | kConform | kBench | kFloat16 | kBudget | kExportable, ""},
  CatalogueEntry{"f_comb",             "F_COMB",                  7, Evaluator::lobe,               Model::f_comb,               kAllSources, kRender | kConform | kBench | kFloat16 | kBudget | kExportable, "c q(u): 3 selects, two-step Horner, times c (the library's form)"},
  CatalogueEntry{"f_comb_minimax",     "F_COMB minimax (fcomb)",  9, Evaluator::lobe,               Model::f_comb_minimax,       kExactOnly | source_bit(CoeffSource::per_pixel_fit),
                                                                                                                                             kRender | kConform | kBench | kFloat16 | kBudget | kExportable, "fcomb's minimax fit, F_COMB's shape"},
  CatalogueEntry{"fast_pow",           "fast pow (fcomb)",       11, Evaluator::lobe,               Model::fast_pow,             0,           kRender | kConform | kBench | kBudget,
                 "exp2(n log2 c) by two pinned cubics and bit operations (2.2e-4)"},
  CatalogueEntry{"f_comb_fit",         "F_COMB (fits in shader)", 8, Evaluator::lobe_fit_in_shader, Model::f_comb,               source_bit(CoeffSource::paper_fit),
                                                                                                                                             kRender | kConform | kBench, "coefficients from n in the shader"},
  CatalogueEntry{"f_comb_minimax_pp",  "F_COMB minimax per pixel", 10, Evaluator::lobe_fit_in_shader, Model::f_comb_minimax,     source_bit(CoeffSource::per_pixel_fit),
                                                                                                                                             kRender | kConform | kBench, "minimax block from n in the shader (select, Horner in 1/n), then the lobe"},
  CatalogueEntry{"f_pieces",           "F_PIECES (fcomb)",      110, Evaluator::pieces,             std::nullopt,                0,           kConform | kBench, "k cubic pieces (1e-3), block in registers, coefficients by selects"},
  CatalogueEntry{"f_pieces_indexed",   "F_PIECES (indexed load)",  111, Evaluator::pieces_indexed,     std::nullopt,                0,           kConform | kBench, "k cubic pieces (1e-3), coeff[i] loaded from the buffer per evaluation"},
  CatalogueEntry{"cook_torrance",      "Cook-Torrance (Beckmann)",   20, Evaluator::cook_torrance,      std::nullopt,                0,           kRender | kConform | kBench,
                 "physically based: Beckmann D, Schlick F, Cook-Torrance G, from 4 cosines (3 of them c times a factor)"},
  CatalogueEntry{"low_abc",            "Löw ABC",                21, Evaluator::low_abc,            std::nullopt,                0,           kRender | kConform | kBench,
                 "physically based: Löw ABC S, Schlick F, Cook-Torrance G, from 4 cosines (3 of them c times a factor)"},
};
// clang-format on

namespace detail {
constexpr std::size_t count_lobe_rows() {
  std::size_t k = 0;
  for (const auto& e : kCatalogue) k += e.is_lobe() ? 1 : 0;
  return k;
}
}  // namespace detail

// Every Model, in catalogue order.
inline constexpr auto kAllModels = [] {
  std::array<Model, detail::count_lobe_rows()> out{};
  std::size_t i = 0;
  for (const auto& e : kCatalogue) {
    if (e.is_lobe()) out[i++] = *e.model;
  }
  return out;
}();

// Each Model has exactly one lobe row, and the enum's values are 0..k-1: a Model without a row (or a row whose
// model is listed twice) does not compile. Extend the last name here together with the enum.
static_assert(static_cast<std::size_t>(Model::fast_pow) + 1 == kAllModels.size(),
              "every fcomb::Model needs exactly one Evaluator::lobe row in kCatalogue");
static_assert([] {
  for (std::size_t i = 0; i < kAllModels.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (kAllModels[i] == kAllModels[j]) return false;
    }
  }
  return true;
}());
static_assert(
    [] {
      for (std::size_t i = 0; i < kCatalogue.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
          if (kCatalogue[i].name == kCatalogue[j].name || kCatalogue[i].glsl_id == kCatalogue[j].glsl_id) return false;
        }
        const auto& e = kCatalogue[i];
        if (e.model.has_value() != (e.is_lobe() || e.evaluator == Evaluator::lobe_fit_in_shader)) return false;
      }
      return true;
    }(),
    "catalogue names and GLSL ids are unique, and exactly the lobe rows name a Model");

// The lobe row of a Model.
constexpr const CatalogueEntry& catalogue_entry(Model m) {
  for (const auto& e : kCatalogue) {
    if (e.is_lobe() && e.model == m) return e;
  }
  return kCatalogue[0];  // unreachable: the static_asserts above give every Model a row
}

// The row of that name, any evaluator; nullptr when there is none.
constexpr const CatalogueEntry* find_catalogue_entry(std::string_view name) {
  for (const auto& e : kCatalogue) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

}  // namespace fcomb
