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

// A model's max abs error against c^n on the GPU in n's band ([1, 5), [5, 32), [32, 100), [100, 256), [256, 1000),
// [1000, 10000]): the committed conformance run's (report/data/conform.json, lavapipe, embedded at build time).
// Exact pow is not exact there (its exp2/log2 reach 1.0e-3 in the top band). Every kBudget row has one (checked on
// first use: std::logic_error otherwise).
double measured_gpu_error(Model m, double n);

// What the budget compares, the model's error on the GPU at n: for pow, its measured error in n's band; for every
// other model, its double-formula error at n (exact coefficients, measured as `fcomb analyze` does) plus the GPU's
// largest departure from that formula in the conformance run (<= 4e-7 for the polynomials on lavapipe).
double budget_error(Model m, double n, double formula_error);

struct BudgetChoice {
  Model model;
  double cost;
  double max_error;           // budget_error of the chosen model at n
  bool within_budget = true;  // false: no model met the budget; the choice is the most accurate one
};

// The cheapest model (ties: the more accurate) whose budget_error at n is <= budget. When none is (a budget below
// even pow's measured GPU error), the most accurate model, with within_budget false.
// Throws DomainError for a budget that is not positive and finite, or n outside [1, 10000].
BudgetChoice cheapest_within_budget(double budget, double n, const std::vector<ModelCost>& costs);

}  // namespace fcomb
