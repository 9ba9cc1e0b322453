// Error-budget selection: the cheapest model within the budget, by cost; never one over the budget.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <fstream>
#include <limits>
#include <map>

#include <nlohmann/json.hpp>

#include "analysis/error_budget.hpp"
#include "analysis/error_metrics.hpp"
#include "models/catalogue.hpp"
#include "models/domain.hpp"

namespace fcomb {
namespace {

// max |F - c^n| by brute force, independent of the selector's measure_error (its c grid, its junction and cut
// points): 400 001 points uniform in u = n (1 - c) over the lobe, u in [0, min(n, 30)] (c^n < 1e-13 beyond), and
// 20 001 uniform in c for the far tail, against std::pow. Being a grid it can only underestimate the true maximum
// (by at most ~1e-4 here, the step times the error's slope).
double dense_max_abs(Model model, double n) {
  if (model == Model::blinn_phong) return 0.0;
  const ModelInstance m(model, n);
  double worst = 0.0;
  auto at = [&](double c) { worst = std::max(worst, std::abs(m(c) - std::pow(c, n))); };
  const double span = std::min(n, 30.0);
  constexpr int kLobe = 400000, kTail = 20000;
  for (int i = 0; i <= kLobe; ++i) at(1.0 - span * i / kLobe / n);
  for (int i = 0; i <= kTail; ++i) at(static_cast<double>(i) / kTail);
  return worst;
}

TEST(ErrorBudget, PicksTheCheapestModelWithinTheBudget) {
  const auto costs = default_model_costs();
  // 0.3 admits Schlick (0.20 max abs) and F_KV (0.28), the two cheapest models: whichever the benchmark file says
  // is cheaper; 1e-6 admits only exact pow.
  auto cost_of = [&](Model m) {
    return std::find_if(costs.begin(), costs.end(), [&](const ModelCost& mc) { return mc.model == m; })->cost;
  };
  const Model cheapest = cost_of(Model::schlick) < cost_of(Model::f_kv) ? Model::schlick : Model::f_kv;
  EXPECT_EQ(cheapest_within_budget(0.3, 80.0, costs).model, cheapest);
  EXPECT_EQ(cheapest_within_budget(1e-6, 80.0, costs).model, Model::blinn_phong);
  for (double n : {1.0, 5.0, 36.0, 80.0, 256.0, 1000.0, 10000.0}) {
    std::map<Model, double> dense;
    for (const ModelCost& mc : costs) dense[mc.model] = dense_max_abs(mc.model, n);
    for (double budget : {0.2, 0.05, 0.01, 0.004, 0.001}) {
      const BudgetChoice c = cheapest_within_budget(budget, n, costs);
      EXPECT_LE(c.max_error, budget) << n << " " << budget;
      // The choice is within the budget by the independent measure too ...
      EXPECT_LE(dense[c.model], budget) << to_string(c.model) << " n=" << n << " budget=" << budget;
      // ... and no cheaper model is: each is over the budget by the independent measure, up to the grid's
      // underestimate (2 % of the budget).
      for (const ModelCost& mc : costs) {
        if (mc.cost < c.cost) {
          EXPECT_GT(dense[mc.model], 0.98 * budget)
              << to_string(mc.model) << " is cheaper and within budget: n=" << n << " budget=" << budget;
        }
      }
    }
  }
}

TEST(ErrorBudget, BadInputIsADomainError) {
  const auto costs = default_model_costs();
  EXPECT_THROW(cheapest_within_budget(0.0, 80.0, costs), DomainError);
  EXPECT_THROW(cheapest_within_budget(-1.0, 80.0, costs), DomainError);
  EXPECT_THROW(cheapest_within_budget(std::numeric_limits<double>::quiet_NaN(), 80.0, costs), DomainError);
  EXPECT_THROW(cheapest_within_budget(0.01, 0.5, costs), DomainError);
  EXPECT_THROW(model_costs_from_bench("/nonexistent/bench.json"), DomainError);
  const std::string bad = testing::TempDir() + "/not_bench.json";
  std::ofstream(bad) << R"({"throughput": 3})";
  EXPECT_THROW(model_costs_from_bench(bad), DomainError);
}

// The defaults are the committed benchmark's numbers (embedded at build time), not a copy that can drift: each
// catalogue budget candidate appears once, with exactly the coherent median report/data/bench.json holds.
TEST(ErrorBudget, DefaultCostsAreTheCommittedBenchmark) {
  const auto defaults = default_model_costs();
  const auto committed = model_costs_from_bench(FCOMB_REPORT_BENCH_JSON);
  ASSERT_EQ(defaults.size(), committed.size());
  for (std::size_t i = 0; i < defaults.size(); ++i) {
    EXPECT_EQ(defaults[i].model, committed[i].model) << i;
    EXPECT_EQ(defaults[i].cost, committed[i].cost) << to_string(defaults[i].model);
  }
  for (const CatalogueEntry& e : kCatalogue) {
    if (!e.has(kBudget)) continue;
    const auto count =
        std::count_if(defaults.begin(), defaults.end(), [&](const ModelCost& c) { return c.model == e.model; });
    EXPECT_EQ(count, 1) << e.name;
  }
}

// The README's budget table is generated (tools/readme_tables.py) from the committed analyze.json: each of its
// choices must be what the selector picks now, at the cost the embedded benchmark gives.
TEST(ErrorBudget, TheCommittedTableIsWhatTheSelectorPicks) {
  std::ifstream in(FCOMB_REPORT_ANALYZE_JSON);
  ASSERT_TRUE(in) << FCOMB_REPORT_ANALYZE_JSON;
  const nlohmann::json table = nlohmann::json::parse(in).at("error_budget");
  ASSERT_FALSE(table.empty());
  const auto costs = default_model_costs();
  for (const auto& row : table) {
    const double n = row.at("n").get<double>(), budget = row.at("budget").get<double>();
    const BudgetChoice c = cheapest_within_budget(budget, n, costs);
    EXPECT_EQ(to_string(c.model), row.at("model").get<std::string>()) << "n=" << n << " E=" << budget;
    EXPECT_EQ(c.cost, row.at("cost").get<double>()) << "n=" << n << " E=" << budget;
  }
}

TEST(ErrorBudget, CostsComeFromABenchFile) {
  const auto costs = model_costs_from_bench(FCOMB_REPORT_BENCH_JSON);
  bool has_pow = false;
  for (const auto& c : costs) {
    EXPECT_GT(c.cost, 0.0) << to_string(c.model);
    has_pow = has_pow || (c.model == Model::blinn_phong && c.cost == 1.0);
  }
  EXPECT_TRUE(has_pow);
}

// The budget charges each model its measured GPU error (issue 24 item 6): pow is not exact on the GPU (lavapipe's
// exp2/log2 reach 1.0e-3 from c^n for n in [1000, 10000]), so a budget below that picks the fast pow (2.2e-4) where
// pow used to qualify, and a budget below every model's error says so (within_budget false) and picks the most
// accurate. The measured errors are the committed conformance run's, exactly.
TEST(ErrorBudget, ChargesTheMeasuredGpuError) {
  std::ifstream in(FCOMB_REPORT_CONFORM_JSON);
  ASSERT_TRUE(in) << FCOMB_REPORT_CONFORM_JSON;
  const nlohmann::json conform = nlohmann::json::parse(in);
  double pow_top = 0.0, pow_mid = 0.0, fast_vs_formula = 0.0;
  for (const auto& v : conform.at("variants")) {
    if (v.at("name") == "blinn_phong") {
      for (const auto& b : v.at("approximation_error")) {
        if (b.at("band") == "[1000, 10000]") pow_top = b.at("max_abs").get<double>();
        if (b.at("band") == "[32, 100)") pow_mid = b.at("max_abs").get<double>();
      }
    }
    if (v.at("name") == "fast_pow") fast_vs_formula = v.at("max_abs_vs_reference").get<double>();
  }
  ASSERT_GT(pow_top, 0.0);
  EXPECT_EQ(measured_gpu_error(Model::blinn_phong, 2000.0), pow_top);
  EXPECT_EQ(measured_gpu_error(Model::blinn_phong, 10000.0), pow_top);
  EXPECT_EQ(measured_gpu_error(Model::blinn_phong, 50.0), pow_mid);
  EXPECT_EQ(budget_error(Model::fast_pow, 2000.0, 2.0e-4), 2.0e-4 + fast_vs_formula);
  const auto costs = default_model_costs();
  // Below pow's measured error and above the fast pow's: not pow (which qualified before), within budget.
  const double between_budget = 0.5 * (pow_top + 2.3e-4);
  const BudgetChoice between = cheapest_within_budget(between_budget, 2000.0, costs);
  EXPECT_NE(between.model, Model::blinn_phong);
  EXPECT_TRUE(between.within_budget);
  EXPECT_LE(between.max_error, between_budget);
  // Below every model's error: nothing meets it; the most accurate model is chosen and flagged.
  const BudgetChoice none = cheapest_within_budget(1e-5, 2000.0, costs);
  EXPECT_FALSE(none.within_budget);
  EXPECT_NE(none.model, Model::blinn_phong);
  for (const ModelCost& mc : costs) {
    const double formula = mc.model == Model::blinn_phong
                               ? 0.0
                               : measure_error(ModelInstance(mc.model, 2000.0), epicenter_u(2000.0)).max_abs;
    EXPECT_GE(budget_error(mc.model, 2000.0, formula), none.max_error) << to_string(mc.model);
  }
  std::printf("n = 2000: budget %.3g picks %s; budget 1e-5: none meets it, the most accurate is %s (%.3g)\n",
              between_budget, std::string(to_string(between.model)).c_str(), std::string(to_string(none.model)).c_str(),
              none.max_error);
  // Where pow's measured error is small, pow still qualifies for a budget the fast pow misses.
  const BudgetChoice tight = cheapest_within_budget(5e-5, 50.0, costs);
  EXPECT_EQ(tight.model, Model::blinn_phong);
  EXPECT_TRUE(tight.within_budget);
  EXPECT_EQ(tight.max_error, pow_mid);
  EXPECT_THROW(measured_gpu_error(Model::phong, 80.0), DomainError);  // not a budget model
}

}  // namespace
}  // namespace fcomb
