// `fcomb analyze`: every model's error against exact Blinn-Phong, the paper's claims beside ours, and the data
// behind the paper's Figs. 1-7 (plotted by tools/plot_figures.py).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "analysis/paper_claims.hpp"
#include "analysis/report_tables.hpp"
#include "analysis/source_distance.hpp"
#include "analysis/sweep.hpp"
#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "io/output_files.hpp"
#include "models/domain.hpp"

namespace fcomb::cli {
namespace {

struct AnalyzeOptions {
  std::string out_dir = "out/analyze";
  std::string json_path;
  double n_max = 1000.0;
  unsigned threads = 0;
  bool quiet = false;
};

std::vector<double> integers(double lo, double hi) {
  std::vector<double> v;
  for (double n = lo; n <= hi; n += 1.0) v.push_back(n);
  return v;
}

const std::vector<double> kBudgets{0.05, 0.01, 0.002};
const std::vector<double> kBudgetNs{1, 2, 5, 10, 20, 36, 80, 128, 256, 512, 1000};

int run(const AnalyzeOptions& o) {
  require_shininess(o.n_max, 256.0, kMaxShininess, "--n-max");
  // More threads than this only costs start-up time (the sweep has ~10^4 rows): refuse before spawning them.
  if (o.threads > 256)
    throw DomainError(fmt::format("--threads must be in [0, 256] (0: all cores), not {}", o.threads));
  const std::filesystem::path out = o.out_dir;
  // The seven files (and --json) appear together or not at all; staged now, an unwritable one fails before the sweep.
  io::StagedOutputs outputs;
  for (const char* f :
       {"analyze.md", "metrics.csv", "sources.csv", "curves.csv", "connect.csv", "near_connect.csv", "analyze.json"}) {
    outputs.stage(out / f);
  }
  if (!o.json_path.empty()) outputs.stage(o.json_path);
  auto progress = [&](const std::string& what) {
    if (!o.quiet) std::fprintf(stderr, "fcomb analyze: %s\n", what.c_str());
  };
  const auto t0 = std::chrono::steady_clock::now();
  progress(fmt::format("error sweep over n = 1 .. {:g} for {} models and their coefficient sources", o.n_max,
                       kAllModels.size()));
  const auto rows = sweep_models(integers(1.0, o.n_max), o.threads);
  progress("coefficient sources against the exact solve");
  std::vector<double> distance_ns = integers(1.0, 256.0);
  for (double n : {300.0, 500.0, 1000.0, 2000.0, 5000.0, 10000.0}) distance_ns.push_back(n);
  const auto distances = source_distances(distance_ns);
  const auto claims = check_paper_claims(rows);

  const std::string markdown =
      "## The paper's claims (Romanyuk et al. 2023, Figs. 5-7)\n\n" + claims_markdown(claims) +
      "\n## Every model against exact Blinn-Phong c^n\n\n" + model_summary_markdown(rows, o.n_max) +
      "\n## Coefficient sources against the exact solve\n\n" + source_distance_markdown(distances) +
      "\n## Which model an error budget picks (cheapest within the budget; compute cost relative to pow on "
      "lavapipe in brackets)\n\n" +
      budget_markdown(rows, kBudgets, kBudgetNs);
  std::fputs(markdown.c_str(), stdout);

  progress("writing " + out.string());
  outputs.write(out / "analyze.md", markdown);
  outputs.write(out / "metrics.csv", metrics_csv(rows));
  outputs.write(out / "sources.csv", source_distance_csv(distances));
  outputs.write(out / "curves.csv", curves_csv({36.0, 70.0, 80.0}));
  outputs.write(out / "connect.csv", connect_csv());
  outputs.write(out / "near_connect.csv", near_connect_csv({36.0, 70.0, 80.0, 150.0}));
  const nlohmann::json summary = {
      {"paper_claims", claims_json(claims)},
      {"error_budget", budget_json(rows, kBudgets, kBudgetNs)},
      {"models", model_summary_json(rows, o.n_max)},
      {"n_max", o.n_max},
      {"files", {"analyze.md", "metrics.csv", "sources.csv", "curves.csv", "connect.csv", "near_connect.csv"}}};
  outputs.write(out / "analyze.json", summary.dump(2) + "\n");
  if (!o.json_path.empty()) outputs.write(o.json_path, summary.dump(2) + "\n");
  outputs.commit();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  progress(fmt::format("done in {:.1f} s", secs));
  return kExitOk;
}

}  // namespace

Command add_analyze_command(CLI::App& app) {
  auto o = std::make_shared<AnalyzeOptions>();
  CLI::App* sub = app.add_subcommand("analyze", "reproduce the paper's error figures; write tables and CSV");
  sub->add_option("--out", o->out_dir, "output folder (default out/analyze)");
  sub->add_option("--json", o->json_path, "also write the summary JSON to this path");
  sub->add_option("--n-max", o->n_max, "largest n of the wide sweep, in [256, 10000] (default 1000)");
  sub->add_option("--threads", o->threads, "worker threads (default: all cores)");
  sub->add_flag("--quiet", o->quiet, "no progress on stderr");
  return [o] { return run(*o); };
}

}  // namespace fcomb::cli
