#include "analysis/error_budget.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <fstream>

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

}  // namespace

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
  std::optional<BudgetChoice> best;
  const double epi = epicenter_u(n);
  for (const ModelCost& mc : costs) {
    const ModelInstance m(mc.model, n);
    const double err = mc.model == Model::blinn_phong ? 0.0 : measure_error(m, epi).max_abs;
    if (err > budget) continue;
    if (!best || mc.cost < best->cost || (mc.cost == best->cost && err < best->max_error)) {
      best = BudgetChoice{mc.model, mc.cost, err};
    }
  }
  if (!best) return {Model::blinn_phong, 1.0, 0.0};  // the costs listed no pow: exact is still correct
  return *best;
}

}  // namespace fcomb
