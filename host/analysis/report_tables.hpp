// Text renderings of the analysis: the markdown tables `fcomb analyze` prints and the CSV files it writes.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/paper_claims.hpp"
#include "analysis/source_distance.hpp"
#include "analysis/sweep.hpp"

namespace fcomb {

std::string claims_markdown(const std::vector<ClaimCheck>& claims);
std::string model_summary_markdown(const std::vector<SweepRow>& rows, double n_max);
std::string source_distance_markdown(const std::vector<SourceDistanceRow>& rows);
// Which model an error budget picks at each n (the cheapest by `default_model_costs` whose max abs error in `rows`
// is within the budget): what `fcomb render --max-error` does per material.
std::string budget_markdown(const std::vector<SweepRow>& rows, const std::vector<double>& budgets,
                            const std::vector<double>& ns);
nlohmann::json budget_json(const std::vector<SweepRow>& rows, const std::vector<double>& budgets,
                           const std::vector<double>& ns);

std::string metrics_csv(const std::vector<SweepRow>& rows);
std::string source_distance_csv(const std::vector<SourceDistanceRow>& rows);
// Curves of every model (exact coefficients) over gamma for each n, up to where c^n < 1e-4 (or pi/2).
std::string curves_csv(const std::vector<double>& ns);
// connect(n) from the three sources, integer n in [5, 256].
std::string connect_csv();
// F_KV and F_KUB2 within +-0.05 rad of the exact connect angle (paper Fig. 3).
std::string near_connect_csv(const std::vector<double>& ns);

nlohmann::json claims_json(const std::vector<ClaimCheck>& claims);
nlohmann::json model_summary_json(const std::vector<SweepRow>& rows, double n_max);

}  // namespace fcomb
