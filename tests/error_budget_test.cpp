// Error-budget selection: the cheapest model within the budget, by cost; never one over the budget.
#include <gtest/gtest.h>

#include <fstream>
#include <limits>

#include "analysis/error_budget.hpp"
#include "analysis/error_metrics.hpp"
#include "models/domain.hpp"

namespace fcomb {
namespace {

TEST(ErrorBudget, PicksTheCheapestModelWithinTheBudget) {
  const auto costs = default_model_costs();
  // 0.3 admits F_KV (0.28 max abs, the cheapest); 1e-6 admits only exact pow.
  EXPECT_EQ(cheapest_within_budget(0.3, 80.0, costs).model, Model::f_kv);
  EXPECT_EQ(cheapest_within_budget(1e-6, 80.0, costs).model, Model::blinn_phong);
  for (double n : {1.0, 5.0, 36.0, 80.0, 256.0, 1000.0, 10000.0}) {
    for (double budget : {0.2, 0.05, 0.01, 0.004, 0.001}) {
      const BudgetChoice c = cheapest_within_budget(budget, n, costs);
      EXPECT_LE(c.max_error, budget) << n << " " << budget;
      // No qualifying model is cheaper than the choice.
      for (const ModelCost& mc : costs) {
        const double err =
            mc.model == Model::blinn_phong ? 0.0 : measure_error(ModelInstance(mc.model, n), epicenter_u(n)).max_abs;
        if (err <= budget) {
          EXPECT_GE(mc.cost, c.cost) << to_string(mc.model) << " n=" << n << " budget=" << budget;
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

TEST(ErrorBudget, CostsComeFromABenchFile) {
  const auto costs = model_costs_from_bench(FCOMB_REPORT_BENCH_JSON);
  bool has_pow = false;
  for (const auto& c : costs) {
    EXPECT_GT(c.cost, 0.0) << to_string(c.model);
    has_pow = has_pow || (c.model == Model::blinn_phong && c.cost == 1.0);
  }
  EXPECT_TRUE(has_pow);
}

}  // namespace
}  // namespace fcomb
