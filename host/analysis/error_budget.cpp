#include "analysis/error_budget.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "analysis/error_metrics.hpp"
#include "models/domain.hpp"

namespace fcomb {

std::vector<ModelCost> default_model_costs() {
  // Compute cost relative to pow of each catalogue kBudget row, from the benchmark (error_budget.hpp).
  static constexpr std::pair<Model, double> kCost[] = {
      {Model::blinn_phong, 1.00}, {Model::schlick, 1.10},       {Model::spherical_gaussian, 0.66},
      {Model::f_kv, 0.40},        {Model::f_kub, 0.52},         {Model::f_kub2, 0.53},
      {Model::f_comb, 0.66},      {Model::f_comb_minimax, 0.66}};
  std::vector<ModelCost> out;
  for (const CatalogueEntry& e : kCatalogue) {
    if (!e.has(kBudget)) continue;
    const auto* c =
        std::find_if(std::begin(kCost), std::end(kCost), [&](const auto& mc) { return mc.first == e.model; });
    if (c == std::end(kCost)) throw std::logic_error(fmt::format("error budget: no default cost for {}", e.name));
    out.push_back({c->first, c->second});
  }
  return out;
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
    throw DomainError(fmt::format("{}: not a `fcomb bench --json` file ({})", path.string(), e.what()));
  }
  if (out.empty()) throw DomainError(fmt::format("{}: no model costs in it", path.string()));
  return out;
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
