#include "analysis/error_budget.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <cstdio>
#include <fstream>
#include <optional>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "analysis/error_metrics.hpp"
#include "analysis/report_data.hpp"
#include "models/domain.hpp"

namespace fcomb {

namespace {

// The coherent-input medians of ratio_to_pow for every catalogue kBudget row in a `fcomb bench --json` document;
// `what` names the document in messages.
std::vector<ModelCost> costs_from_bench_json(const nlohmann::json& j, const std::string& what) {
  std::vector<ModelCost> out;
  try {
    for (const auto& run : j.at("throughput")) {
      if (run.at("distribution") != "coherent") continue;
      for (const auto& k : run.at("kernels")) {
        const auto m = parse_model(k.at("name").get<std::string>());
        if (m && catalogue_entry(*m).has(kBudget)) out.push_back({*m, k.at("ratio_to_pow").at("median").get<double>()});
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw DomainError(fmt::format("{}: not a `fcomb bench --json` file ({})", what, e.what()));
  }
  if (out.empty()) throw DomainError(fmt::format("{}: no model costs in it", what));
  return out;
}

struct GpuBand {
  double lo, hi;  // [lo, hi), or [lo, hi] for the band that ends at the top of the range
  bool closed;
  double max_abs;
};

// "[1, 5)" / "[1000, 10000]" -> the band; nullopt for anything else.
std::optional<GpuBand> parse_band(const std::string& text, double max_abs) {
  double lo = 0.0, hi = 0.0;
  char close = 0;
  if (std::sscanf(text.c_str(), "[%lf, %lf%c", &lo, &hi, &close) != 3 || (close != ')' && close != ']')) return {};
  return GpuBand{lo, hi, close == ']', max_abs};
}

struct GpuErrors {
  std::vector<GpuBand> against_pow;  // max |GPU - c^n| per n band
  double against_formula = 0.0;      // max |GPU - the model's double formula| over the whole grid
};

// Each kBudget model's measured errors from the embedded conformance run (the float32 variant of its name).
const std::vector<std::pair<Model, GpuErrors>>& gpu_errors() {
  static const auto errors = [] {
    const std::string what = "report/data/conform.json (embedded)";
    std::vector<std::pair<Model, GpuErrors>> out;
    const nlohmann::json j = nlohmann::json::parse(report_data("conform.json"));
    for (const auto& v : j.at("variants")) {
      const std::string name = v.at("name").get<std::string>();
      const auto m = parse_model(name);
      if (!m || !catalogue_entry(*m).has(kBudget) || !v.contains("approximation_error")) continue;
      GpuErrors e;
      e.against_formula = v.at("max_abs_vs_reference").get<double>();
      for (const auto& b : v.at("approximation_error")) {
        const auto band = parse_band(b.at("band").get<std::string>(), b.at("max_abs").get<double>());
        if (!band) throw std::logic_error(fmt::format("{}: {} has a band that is not [a, b) or [a, b]", what, name));
        e.against_pow.push_back(*band);
      }
      out.emplace_back(*m, std::move(e));
    }
    for (const CatalogueEntry& e : kCatalogue) {
      if (e.has(kBudget) && std::none_of(out.begin(), out.end(), [&](const auto& p) { return p.first == e.model; })) {
        throw std::logic_error(fmt::format("error budget: {} has no GPU error for {}", what, e.name));
      }
    }
    return out;
  }();
  return errors;
}

const GpuErrors& gpu_errors_of(Model m) {
  for (const auto& [model, e] : gpu_errors()) {
    if (model == m) return e;
  }
  throw DomainError(fmt::format("no measured GPU error for {} (not an error-budget model)", to_string(m)));
}

}  // namespace

double measured_gpu_error(Model m, double n) {
  for (const GpuBand& b : gpu_errors_of(m).against_pow) {
    if (n >= b.lo && (n < b.hi || (b.closed && n <= b.hi))) return b.max_abs;
  }
  throw DomainError(fmt::format("no measured GPU error for {} at n = {}", to_string(m), n));
}

double budget_error(Model m, double n, double formula_error) {
  // pow's formula is c^n itself: its band's measured error is its whole error at that n. Every other model: its
  // double formula's error at n plus the GPU's largest departure from that formula (the triangle inequality; the
  // bands would charge it the formula's worst n of the band, e.g. Schlick's 0.15 at n = 1 where it is exact).
  if (m == Model::blinn_phong) return measured_gpu_error(m, n);
  return formula_error + gpu_errors_of(m).against_formula;
}

std::vector<ModelCost> default_model_costs() {
  // Parsed once: the embedded file is fixed for the life of the program.
  static const std::vector<ModelCost> costs = [] {
    const std::string what = "report/data/bench.json (embedded)";
    std::vector<ModelCost> out = costs_from_bench_json(nlohmann::json::parse(report_data("bench.json")), what);
    // Every candidate must have a measured cost: a model the benchmark lacks would silently never be chosen.
    for (const CatalogueEntry& e : kCatalogue) {
      if (!e.has(kBudget)) continue;
      if (std::none_of(out.begin(), out.end(), [&](const ModelCost& mc) { return mc.model == e.model; })) {
        throw std::logic_error(fmt::format("error budget: {} has no cost for {}", what, e.name));
      }
    }
    return out;
  }();
  return costs;
}

std::vector<ModelCost> model_costs_from_bench(const std::filesystem::path& path) {
  std::error_code ec;
  // A folder reads as an empty stream and a FIFO may never end: only a regular file is a benchmark result.
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw DomainError(fmt::format("--costs {}: not a regular file", path.string()));
  }
  std::ifstream in(path);
  if (!in) throw DomainError(fmt::format("cannot read costs from {}", path.string()));
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw DomainError(fmt::format("{}: not JSON ({})", path.string(), e.what()));
  }
  return costs_from_bench_json(j, path.string());
}

BudgetChoice cheapest_within_budget(double budget, double n, const std::vector<ModelCost>& costs) {
  if (!(budget > 0.0) || !std::isfinite(budget))
    throw DomainError(fmt::format("--max-error {} is not positive", budget));
  require_shininess(n, kMinShininess, kMaxShininess, "error budget");
  std::optional<BudgetChoice> best, most_accurate;
  const double epi = epicenter_u(n);
  for (const ModelCost& mc : costs) {
    const ModelInstance m(mc.model, n);
    const double err = budget_error(mc.model, n, mc.model == Model::blinn_phong ? 0.0 : measure_error(m, epi).max_abs);
    if (!most_accurate || err < most_accurate->max_error) most_accurate = BudgetChoice{mc.model, mc.cost, err, false};
    if (err > budget) continue;
    if (!best || mc.cost < best->cost || (mc.cost == best->cost && err < best->max_error)) {
      best = BudgetChoice{mc.model, mc.cost, err};
    }
  }
  if (best) return *best;
  if (most_accurate) return *most_accurate;
  return {Model::blinn_phong, 1.0, measured_gpu_error(Model::blinn_phong, n), false};  // the costs listed nothing
}

}  // namespace fcomb
