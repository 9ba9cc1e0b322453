#include "export/brdf_export.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

#include <fmt/format.h>

#include "export/export_glsl.hpp"
#include "models/domain.hpp"
#include "models/f_comb.hpp"
#include "models/f_comb_minimax.hpp"
#include "models/f_kub.hpp"
#include "models/f_kub2.hpp"
#include "models/f_kv.hpp"

#ifndef FCOMB_VERSION
#define FCOMB_VERSION "unknown"
#endif

namespace fcomb::brdf {
namespace {

// The catalogue's kExportable rows, in its order.
constexpr auto kExportable = [] {
  constexpr std::size_t count = [] {
    std::size_t k = 0;
    for (const CatalogueEntry& e : kCatalogue) k += e.has(fcomb::kExportable) ? 1 : 0;
    return k;
  }();
  std::array<Model, count> out{};
  std::size_t i = 0;
  for (const CatalogueEntry& e : kCatalogue) {
    if (e.has(fcomb::kExportable)) out[i++] = *e.model;
  }
  return out;
}();

// A GLSL float literal that round-trips the float nearest x: always with a '.', so it is never an int.
std::string lit(double x) {
  std::string s = fmt::format("{:.9g}", static_cast<float>(x));
  const auto e = s.find_first_of("eE");
  const std::string mantissa = s.substr(0, e);
  if (mantissa.find_first_of(".") == std::string::npos && mantissa.find("inf") == std::string::npos &&
      mantissa.find("nan") == std::string::npos) {
    s.insert(e == std::string::npos ? s.size() : e, ".0");
  }
  return s;
}

// Replaces every @NAME@ in `text` by its value.
std::string substitute(std::string text, std::initializer_list<std::pair<std::string_view, std::string>> vars) {
  for (const auto& [name, value] : vars) {
    const std::string key = "@" + std::string(name) + "@";
    for (auto pos = text.find(key); pos != std::string::npos; pos = text.find(key, pos + value.size())) {
      text.replace(pos, key.size(), value);
    }
  }
  return text;
}

// The GLSL chunks of shaders/export/, embedded at build time. Every chunk but the first is appended after a blank
// line ("\n" + chunk: each file ends in a newline and starts with its comment).
std::string chunk(std::string_view name) { return "\n" + std::string(export_glsl(name)); }

std::string_view title(Model m) {
  switch (m) {
    case Model::f_kv: return "F_KV";
    case Model::f_kub: return "F_KUB";
    case Model::f_kub2: return "F_KUB2";
    case Model::f_comb: return "F_COMB";
    case Model::f_comb_minimax: return "minimax F_COMB";
    default: return "?";
  }
}

std::string_view description(Model m) {
  switch (m) {
    case Model::f_kv: return "the quadratic 0.786 n c^2 + (1 - 0.786 n) c, clipped at 0 (Romanyuk et al. 2023, sec. 2)";
    case Model::f_kub:
      return "the cubic through (0, 0), (L, 1/18), (R, 1/2), (1, 1) (Romanyuk et al. 2023, sec. 2), 0 past its tail";
    case Model::f_kub2:
      return "the modified cubic through (0, 0), (L, 1/32), (R, 1/8), (cos E, 0.6) (Romanyuk et al. 2023, sec. 3)";
    case Model::f_comb:
      return "F_KV in the epicenter, F_KUB2 in the falloff, joined at connect(n) (Romanyuk et al. 2023, sec. 3)";
    case Model::f_comb_minimax:
      return "F_COMB's shape with minimax coefficients per n (fcomb, beyond the paper; max error 0.0052)";
    default: return "?";
  }
}

// The two vec4 tables (rows a1, a2, b0, b1 and b2, b3, u_junction, u_tail), one node per line.
std::pair<std::string, std::string> minimax_tables() {
  std::string ta, tb;
  for (int i = 0; i < kMinimaxTableNodes; ++i) {
    const MinimaxFcomb m = minimax_fcomb_from_table(minimax_table_node_n(i));
    const char* sep = i + 1 < kMinimaxTableNodes ? "," : "";
    ta += fmt::format("    vec4({}, {}, {}, {}){}  // n = {:.6g}\n", lit(m.q[1]), lit(m.q[2]), lit(m.b[0]), lit(m.b[1]),
                      sep, m.n);
    tb += fmt::format("    vec4({}, {}, {}, {}){}  // n = {:.6g}\n", lit(m.b[2]), lit(m.b[3]), lit(m.u_junction),
                      lit(m.u_tail), sep, m.n);
  }
  // Each line ends in a comment, so the caller puts the closing parenthesis on the next line.
  return {ta, tb};
}

void require_exportable(Model m) {
  if (!is_exportable(m)) {
    throw DomainError(
        fmt::format("export-brdf: model {} is not exported (f_kv, f_kub, f_kub2, f_comb, "
                    "f_comb_minimax)",
                    to_string(m)));
  }
}

// F_COMB's junction for a source; the other models have none.
std::optional<ConnectSource> connect_of(Model m, const Source& s) {
  if (m != Model::f_comb) return std::nullopt;
  return s.connect.value_or(default_connect_source(s.coeffs));
}

// Whether the source is the paper's fitted range [5, 256] (the power-of-two fits, the printed junction formulas).
bool paper_range(Model m, const Source& s) {
  const auto connect = connect_of(m, s);
  return (s.coeffs == CoeffSource::paper_fit && supports_source(m, s.coeffs)) ||
         (connect && *connect != ConnectSource::exact);
}

// The source as the file's title and header say it: "" for the default (exact), else "(paper_fit coefficients,
// paper_simplified junction)".
std::string source_label(Model m, const Source& s) {
  const auto connect = connect_of(m, s);
  if (s.coeffs == CoeffSource::exact && (!connect || *connect == ConnectSource::exact)) return "";
  std::string label = fmt::format(" ({} coefficients", to_string(s.coeffs));
  if (connect) label += fmt::format(", {} junction", to_string(*connect));
  return label + ")";
}

// The 4 coefficients (constant, n, n^2, n^3) of a polynomial in n as a GLSL vec4.
std::string vec4_lit(const std::array<double, 4>& k) {
  return fmt::format("vec4({}, {}, {}, {})", lit(k[0]), lit(k[1]), lit(k[2]), lit(k[3]));
}

// The paper's power-of-two A2, B2, C2 recombined into the numerators P_k of the u-form b_k = P_k(n) / n^k (from
// p(1 - t) = (A + B + C) - (3A + 2B + C) t + (3A + B) t^2 - A t^3, t = u / n, as CubicCoefficients::from_paper_form):
// sums of powers of two, exact in double. `n` picks the piece (B2 changes at n = 32).
std::array<std::array<double, 4>, 4> fit_numerators(double n) {
  const auto f = f_kub2_fit_polynomials(n);
  std::array<std::array<double, 4>, 4> p{};
  for (std::size_t k = 0; k < 4; ++k) {
    p[0][k] = f.A2[k] + f.B2[k] + f.C2[k];
    p[1][k] = -(3.0 * f.A2[k] + 2.0 * f.B2[k] + f.C2[k]);
    p[2][k] = 3.0 * f.A2[k] + f.B2[k];
    p[3][k] = -f.A2[k];
  }
  return p;
}

}  // namespace

std::span<const Model> exportable_models() { return kExportable; }

bool is_exportable(Model m) { return std::find(kExportable.begin(), kExportable.end(), m) != kExportable.end(); }

void require_source(Model m, const Source& s) {
  require_exportable(m);
  if (!supports_source(m, s.coeffs)) {
    throw DomainError(
        fmt::format("export-brdf: {} has no coefficient source {} (paper_closed_form: f_kub, f_kub2, "
                    "f_comb; paper_fit: f_kub2, f_comb)",
                    to_string(m), to_string(s.coeffs)));
  }
}

double min_n(Model m) { return m == Model::f_comb_minimax ? kMinimaxTableMinN : kMinShininess; }

double min_n(Model m, const Source& s) { return paper_range(m, s) ? kPaperFitMinN : min_n(m); }

double max_n(Model m, const Source& s) { return paper_range(m, s) ? kPaperFitMaxN : kMaxN; }

std::vector<Parameter> parameters(Model m, const ExportOptions& o) {
  require_source(m, o.source);
  const double lo = min_n(m, o.source), hi = max_n(m, o.source);
  const double n_max = o.n_max.value_or(std::min(1000.0, hi));
  if (!(n_max > lo && n_max <= hi)) {
    throw DomainError(fmt::format("export-brdf: --n-max must be in ({}, {}] for {}{}, not {}", lo, hi, to_string(m),
                                  source_label(m, o.source), n_max));
  }
  if (!(o.n_default >= lo && o.n_default <= n_max)) {
    throw DomainError(fmt::format("export-brdf: --n-default must be in [{}, {}] for {}{}, not {}", lo, n_max,
                                  to_string(m), source_label(m, o.source), o.n_default));
  }
  return {{"float", "n", fmt::format("{} {} {}", lo, n_max, o.n_default)},
          {"bool", "divide_by_NdotL", "1"},
          {"bool", "normalized", "0"},
          {"bool", "show_error", "0"}};
}

std::string shader_source(Model m, const Source& source) {
  require_source(m, source);
  const std::string slope = lit(kFkvSlope);
  std::string s = substitute(std::string(export_glsl("common.glsl")), {{"SLOPE", slope}});
  const std::string nmin = lit(min_n(m, source)), nmax = lit(max_n(m, source));
  switch (m) {
    case Model::f_kv:
      s += substitute(chunk("f_kv_lobe.glsl"), {{"NMIN", nmin}, {"NMAX", nmax}, {"SLOPE", slope}});
      break;
    case Model::f_kub:
    case Model::f_kub2:
    case Model::f_comb: {
      const bool kub = m == Model::f_kub;
      const double Q = kub ? kFkubQ : kFkub2Q, G = kub ? kFkubG : kFkub2G;
      s += chunk("cubic.glsl");
      const std::string title_text = m == Model::f_comb ? "F_COMB's falloff, F_KUB2" : std::string(title(m));
      if (source.coeffs == CoeffSource::paper_fit) {
        const auto low = fit_numerators(kPaperFitMinN), high = fit_numerators(kPaperFitMaxN);
        s += substitute(chunk("cubic_paper_fit.glsl"), {{"TITLE", title_text},
                                                        {"P0_LOW", vec4_lit(low[0])},
                                                        {"P1_LOW", vec4_lit(low[1])},
                                                        {"P2_LOW", vec4_lit(low[2])},
                                                        {"P3_LOW", vec4_lit(low[3])},
                                                        {"P0_HIGH", vec4_lit(high[0])},
                                                        {"P1_HIGH", vec4_lit(high[1])},
                                                        {"P2_HIGH", vec4_lit(high[2])},
                                                        {"P3_HIGH", vec4_lit(high[3])}});
      } else {
        // paper_closed_form's printed A, B, C are this solve written out (tests/paper_formulas_test.cpp); in float
        // they cancel (b0 off by 0.1 at n = 256), so the same cubic comes from the stable solve.
        const std::string coeffs = source.coeffs == CoeffSource::exact
                                       ? "exact coefficients, as the host's `exact` source"
                                       : "the printed closed form's cubic (the same interpolation system), solved "
                                         "stably";
        const std::string nodes =
            kub ? "(0, 1), (u_R, 1/2), (u_L, 1/18), (n, 0)" : "(u_E, 0.6), (u_R, 1/8), (u_L, 1/32), (n, 0)";
        s += substitute(chunk("cubic_exact.glsl"),
                        {{"TITLE", title_text},
                         {"NODES", nodes},
                         {"COEFFS", coeffs},
                         {"NODE0", kub ? "vec2(0.0, n)" : "fcomb_bx_node(" + lit(-kFkub2JunctionExponent) + ", n)"},
                         {"LNQ", lit(std::log(Q))},
                         {"LNG", lit(std::log(G))},
                         {"V0", kub ? "1.0" : lit(kFkub2JunctionLevel)},
                         {"Q", lit(Q)},
                         {"G", lit(G)}});
      }
      // Two blank lines before fcomb_bx_lobe, as the files have always had (kept for byte-identical output).
      s += "\n";
      std::string connect = "-1.0";
      if (const auto c = connect_of(m, source)) {
        switch (*c) {
          case ConnectSource::exact:
            connect = "fcomb_bx_connect(b, n, u_tail)";
            s += substitute(chunk("connect_exact.glsl"), {{"SLOPE", slope}, {"LNE", lit(-kFkub2JunctionExponent)}});
            break;
          case ConnectSource::paper_precise:
            connect = "fcomb_bx_connect_paper(n)";
            s += chunk("connect_paper_precise.glsl");
            break;
          case ConnectSource::paper_simplified:
            connect = "fcomb_bx_connect_paper(n)";
            s += chunk("connect_paper_simplified.glsl");
            break;
        }
      }
      s += substitute(chunk("cubic_lobe.glsl"), {{"NMIN", nmin}, {"NMAX", nmax}, {"CONNECT", connect}});
      break;
    }
    case Model::f_comb_minimax: {
      constexpr double x0 = 1.0 / kMinimaxTableMinN, x1 = 1.0 / kMinimaxTableMaxN;
      const auto [ta, tb] = minimax_tables();
      s += substitute(chunk("f_comb_minimax_lobe.glsl"), {{"NODES", std::to_string(kMinimaxTableNodes)},
                                                          {"TABLE_A", ta},
                                                          {"TABLE_B", tb},
                                                          {"NMIN", nmin},
                                                          {"NMAX", nmax},
                                                          {"X0", lit(x0)},
                                                          {"SCALE", lit((kMinimaxTableNodes - 1) / (x0 - x1))},
                                                          {"LAST_ROW", std::to_string(kMinimaxTableNodes - 4)}});
      break;
    }
    default: break;
  }
  s += chunk("brdf.glsl");
  return s;
}

std::string file_name(Model m, const Source& source) {
  std::string name = fmt::format("fcomb_{}", to_string(m));
  if (source.coeffs != CoeffSource::exact) name += fmt::format("_{}", to_string(source.coeffs));
  if (const auto c = connect_of(m, source); c && *c != default_connect_source(source.coeffs)) {
    name += fmt::format("_connect_{}", to_string(*c));
  }
  return name + ".brdf";
}

std::string file_text(Model m, const ExportOptions& o) {
  const auto params = parameters(m, o);
  const double n_max = o.n_max.value_or(std::min(1000.0, max_n(m, o.source)));
  const std::string label = source_label(m, o.source);
  std::string t = "analytic\n\n";
  t += fmt::format("# fcomb {} {}{}: {}.\n", FCOMB_VERSION, title(m), label, description(m));
  t += "# Generated by `fcomb export-brdf` for Disney's BRDF Explorer (github.com/wdas/brdf); do not edit.\n";
  t += fmt::format("# n is a slider over [{}, {}]: the shader computes the coefficients from n itself, in float\n",
                   min_n(m, o.source), n_max);
  if (label.empty()) {
    t += "# (the host's exact source; docs/rendering.md gives the precision measured against the host).\n";
  } else {
    const auto connect = connect_of(m, o.source);
    t += fmt::format("# (the host's {} source{}; the shader clamps n to [{}, {}]).\n", to_string(o.source.coeffs),
                     connect ? fmt::format(", connect source {}", to_string(*connect)) : std::string(),
                     min_n(m, o.source), max_n(m, o.source));
  }
  t += "# divide_by_NdotL shows the raw lobe (as blinnphong.brdf); normalized multiplies by (n + 2) / (2 pi);\n";
  t += "# show_error shows |F - pow(N.H, n)| instead of F.\n\n";
  t += "::begin parameters\n";
  for (const auto& p : params) t += fmt::format("{} {} {}\n", p.type, p.name, p.values);
  t += "::end parameters\n\n";
  t += "::begin shader\n\n";
  t += shader_source(m, o.source);
  t += "\n::end shader\n";
  return t;
}

}  // namespace fcomb::brdf
