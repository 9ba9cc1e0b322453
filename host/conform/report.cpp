#include "conform/report.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace fcomb::conform {
namespace {

std::string verdict(const VariantResult& r) {
  if (r.passed()) return "pass";
  std::string why;
  auto add = [&](std::size_t count, const char* what) {
    if (count) why += fmt::format("{}{} {}", why.empty() ? "" : ", ", count, what);
  };
  if (r.checked == 0) why = fmt::format("nothing checked: all {} shininess values skipped", r.skipped_n);
  add(r.failures, "outside tolerance");
  add(r.unwritten, "unwritten");
  add(r.non_finite, "NaN/inf");
  add(r.out_of_range, r.variant.block == Block::brdf ? "negative" : "outside [0, 1]");
  if (!r.absolute_target_met) why += fmt::format("{}max error above {:g}", why.empty() ? "" : ", ", kAbsoluteTarget);
  return "FAIL (" + why + ")";
}

}  // namespace

std::string summary_table(const ConformReport& r) {
  std::string s = fmt::format("device: {} ({}); grid {} inputs x {} shininess values\n\n", r.device, r.driver,
                              r.cosines, r.shininess);
  s += "| variant | source | checked | max abs vs double reference | max error / tolerance | result |\n"
       "|---|---|---|---|---|---|\n";
  for (const auto& v : r.results) {
    // The BRDFs (1/sr, up to ~1e10 at grazing angles) are checked relatively: their column gives the max relative.
    const std::string err = v.variant.block == Block::brdf ? fmt::format("{:.3g} relative", v.max_rel_vs_reference)
                                                           : fmt::format("{:.3g}", v.max_abs_vs_reference);
    s += fmt::format("| {} | {} | {} | {} | {:.3f} | {} |\n", v.variant.name, v.source, v.checked, err,
                     v.max_tolerance_ratio, verdict(v));
  }
  for (const auto& skip : r.skipped_variants) s += fmt::format("\nskipped: {}\n", skip);
  if (!r.inputs_intact) s += "\nFAIL: input buffers changed during the run\n";
  return s;
}

std::string approximation_table(const ConformReport& r) {
  std::string s =
      "| variant | n band | max abs vs c^n | max rel in epicenter | RMS (lobe samples) |\n|---|---|---|---|---|\n";
  for (const auto& v : r.results) {
    for (const auto& b : v.bands) {
      s += fmt::format("| {} | {} | {:.4g} | {:.3f} % | {:.4g} |\n", v.variant.name, b.band, b.max_abs,
                       100.0 * b.max_rel_epicenter, b.rms);
    }
  }
  return s;
}

std::string worst_offenders(const ConformReport& r) {
  std::string s;
  for (const auto& v : r.results) {
    if (v.worst.empty()) continue;
    s += fmt::format("worst offenders, {} ({} = input):\n", v.variant.name,
                     v.variant.precision == Precision::fp32 ? "c" : "t");
    for (const auto& o : v.worst) {
      if (!o.tuple.empty()) {
        s += fmt::format("  (N.L, N.V, N.H, V.H) = ({:.9g})  n = {:.9g}  gpu = {:.9g}  expected = {:.9g} +- {:.3g}\n",
                         fmt::join(o.tuple, ", "), o.n, o.gpu, o.expected, o.tolerance);
        continue;
      }
      s += fmt::format("  x = {:.9g} ({:#010x})  n = {:.9g}  gpu = {:.9g}  expected = {:.9g} +- {:.3g}\n", o.x,
                       std::bit_cast<uint32_t>(o.x), o.n, o.gpu, o.expected, o.tolerance);
    }
  }
  return s;
}

nlohmann::json to_json(const ConformReport& r) {
  nlohmann::json j = {{"device", r.device},
                      {"driver", r.driver},
                      {"inputs", r.cosines},
                      {"shininess", r.shininess},
                      {"inputs_intact", r.inputs_intact},
                      {"passed", r.passed()},
                      {"absolute_target", kAbsoluteTarget},
                      {"skipped", r.skipped_variants}};
  auto& variants = j["variants"] = nlohmann::json::array();
  for (const auto& v : r.results) {
    nlohmann::json jv = {{"name", v.variant.name},
                         {"precision", v.variant.precision == Precision::fp32 ? "fp32" : "fp16"},
                         {"source", v.source},
                         {"checked", v.checked},
                         {"failures", v.failures},
                         {"unwritten", v.unwritten},
                         {"non_finite", v.non_finite},
                         {"out_of_range", v.out_of_range},
                         {"skipped_n", v.skipped_n},
                         {"either_side", v.either_side},
                         {"other_side", v.other_side},
                         {"block", v.variant.block == Block::lobe     ? "lobe"
                                   : v.variant.block == Block::pieces ? "pieces"
                                                                      : "brdf"},
                         {"max_abs_vs_reference", v.max_abs_vs_reference},
                         {"max_rel_vs_reference", v.max_rel_vs_reference},
                         {"max_tolerance_ratio", v.max_tolerance_ratio},
                         {"absolute_target_met", v.absolute_target_met},
                         {"passed", v.passed()}};
    for (const auto& o : v.worst) {
      jv["worst"].push_back(
          {{"input", o.x}, {"n", o.n}, {"gpu", o.gpu}, {"expected", o.expected}, {"tolerance", o.tolerance}});
      if (!o.tuple.empty()) jv["worst"].back()["tuple"] = o.tuple;
    }
    for (const auto& b : v.bands) {
      jv["approximation_error"].push_back(
          {{"band", b.band}, {"max_abs", b.max_abs}, {"max_rel_epicenter", b.max_rel_epicenter}, {"rms", b.rms}});
    }
    variants.push_back(jv);
  }
  return j;
}

}  // namespace fcomb::conform
