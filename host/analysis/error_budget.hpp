// Choosing a model per material by error budget: the cheapest model whose max abs error against c^n at that n
// is within the budget, by measured cost.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "models/model.hpp"

namespace fcomb {

struct ModelCost {
  Model model;
  double cost;  // time relative to exact pow in the same run
};

// The compute costs measured by `fcomb bench` on lavapipe: the committed report/data/bench.json, embedded at build
// time (coherent inputs, n = 80, medians of ratio_to_pow), so they are that file's numbers. One entry per catalogue
// kBudget row; Phong is not one: it is not a substitute for the Blinn lobe (other cosine).
std::vector<ModelCost> default_model_costs();

// Costs from a `fcomb bench --json` file (coherent-input medians of ratio_to_pow), for the device it measured.
// Throws DomainError for an unreadable file or one without the models' kernels.
std::vector<ModelCost> model_costs_from_bench(const std::filesystem::path& bench_json);

struct BudgetChoice {
  Model model;
  double cost;
  double max_error;  // the chosen model's measured max abs error at n
};

// The cheapest model (ties: the more accurate) with max abs error <= budget at n (exact coefficients, measured as
// `fcomb analyze` does). Exact pow always qualifies (error 0 in double), so there is always a choice.
// Throws DomainError for a budget that is not positive and finite, or n outside [1, 10000].
BudgetChoice cheapest_within_budget(double budget, double n, const std::vector<ModelCost>& costs);

}  // namespace fcomb
