#include "report_tables.hpp"

#include <cmath>
#include <map>
#include <numbers>

#include <fmt/format.h>

#include "analysis/error_budget.hpp"
#include "models/blinn_phong.hpp"
#include "models/connect.hpp"
#include "models/f_kub2.hpp"
#include "models/lobe_variable.hpp"

namespace fcomb {
namespace {

std::string num(double v, const char* spec = "{:.4g}") {
  return std::isnan(v) ? std::string("n/a") : fmt::format(fmt::runtime(spec), v);
}
std::string pct(double v) { return std::isnan(v) ? std::string("n/a") : fmt::format("{:.2f} %", 100.0 * v); }
std::string csv_num(double v) { return std::isnan(v) ? std::string() : fmt::format("{:.17g}", v); }

struct Summary {
  Model model;
  CoeffSource source;
  double max_abs_paper = NAN, max_abs_wide = NAN, rel_epi_median = NAN, rms_mean = NAN;
  double kv_share_angle = NAN, kv_share_arc = NAN, n_at_max_abs = NAN;
  int unavailable = 0;
};

std::vector<Summary> summarise(const std::vector<SweepRow>& rows, double n_max) {
  std::vector<Summary> out;
  for (Model m : kAllModels) {
    for (auto s : {CoeffSource::exact, CoeffSource::paper_closed_form, CoeffSource::paper_fit}) {
      if (!supports_source(m, s)) continue;
      Summary x;
      x.model = m;
      x.source = s;
      x.max_abs_paper = max_over_n(rows, m, s, 5, 256, &ErrorMetrics::max_abs);
      x.max_abs_wide = max_over_n(rows, m, s, 1, n_max, &ErrorMetrics::max_abs);
      x.rel_epi_median = median_over_n(rows, m, s, 5, 256, &ErrorMetrics::max_rel_epicenter);
      x.rms_mean = mean_over_n(rows, m, s, 5, 256, &ErrorMetrics::rms);
      double best = -1, sum_angle = 0, sum_arc = 0;
      int shares = 0;
      for (const SweepRow& r : rows) {
        if (r.model != m || r.source != s) continue;
        if (!r.metrics) {
          ++x.unavailable;
          continue;
        }
        if (r.n >= 5 && r.n <= 256 && r.metrics->max_abs > best) {
          best = r.metrics->max_abs;
          x.n_at_max_abs = r.n;
        }
        if (r.n >= 5 && r.n <= 256 && r.metrics->kv_share_angle) {
          sum_angle += *r.metrics->kv_share_angle;
          sum_arc += *r.metrics->kv_share_arc;
          ++shares;
        }
      }
      if (shares) {
        x.kv_share_angle = sum_angle / shares;
        x.kv_share_arc = sum_arc / shares;
      }
      out.push_back(x);
    }
  }
  return out;
}

std::string verdict(const ClaimCheck& c) {
  auto within = [&](double v) { return std::abs(v - c.paper) <= kClaimTolerance * c.paper; };
  if (c.reproduced) return "reproduced (within 10 %)";
  if (within(c.measured_fit)) return "not with exact coefficients; reproduced with the paper's fits";
  return "not reproduced";
}

// The budget's choice at n from the sweep's errors and the measured GPU errors (error_budget.hpp's rule); pow when
// nothing cheaper qualifies (every budget tabled is above pow's measured GPU error).
std::pair<Model, double> budget_choice(const std::vector<SweepRow>& rows, double budget, double n) {
  std::pair<Model, double> best{Model::blinn_phong, 1.0};
  double best_err = 0.0;
  for (const ModelCost& mc : default_model_costs()) {
    for (const SweepRow& r : rows) {
      if (r.model != mc.model || r.source != CoeffSource::exact || r.n != n || !r.metrics) continue;
      const double err = budget_error(mc.model, n, mc.model == Model::blinn_phong ? 0.0 : r.metrics->max_abs);
      if (err <= budget && (mc.cost < best.second || (mc.cost == best.second && err < best_err))) {
        best = {mc.model, mc.cost};
        best_err = err;
      }
    }
  }
  return best;
}

}  // namespace

std::string budget_markdown(const std::vector<SweepRow>& rows, const std::vector<double>& budgets,
                            const std::vector<double>& ns) {
  std::string s = "| n |";
  for (double b : budgets) s += fmt::format(" max error {:g} |", b);
  s += "\n|---|";
  for (std::size_t i = 0; i < budgets.size(); ++i) s += "---|";
  s += "\n";
  for (double n : ns) {
    s += fmt::format("| {:g} |", n);
    for (double b : budgets) {
      const auto [m, cost] = budget_choice(rows, b, n);
      s += fmt::format(" {} ({:.2f}) |", to_string(m), cost);
    }
    s += "\n";
  }
  return s;
}

nlohmann::json budget_json(const std::vector<SweepRow>& rows, const std::vector<double>& budgets,
                           const std::vector<double>& ns) {
  auto j = nlohmann::json::array();
  for (double n : ns) {
    for (double b : budgets) {
      const auto [m, cost] = budget_choice(rows, b, n);
      j.push_back({{"n", n}, {"budget", b}, {"model", to_string(m)}, {"cost", cost}});
    }
  }
  return j;
}

std::string claims_markdown(const std::vector<ClaimCheck>& claims) {
  std::string s =
      "| figure | claim | paper | fcomb (exact) | paper closed form | paper fits | verdict |\n"
      "|---|---|---|---|---|---|---|\n";
  for (const ClaimCheck& c : claims) {
    const bool percent = c.figure != "Fig. 7";
    auto f = [&](double v) { return percent ? pct(v) : num(v, "{:.4f}"); };
    s += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", c.figure, c.claim, f(c.paper), f(c.measured),
                     f(c.measured_closed_form), f(c.measured_fit), verdict(c));
  }
  s += "\nDefinitions:\n";
  for (const ClaimCheck& c : claims) s += fmt::format("- {} {}: {}\n", c.figure, c.claim, c.definition);
  return s;
}

std::string model_summary_markdown(const std::vector<SweepRow>& rows, double n_max) {
  std::string s = fmt::format(
      "| model | source | max abs, n in [5, 256] (at n) | max abs, n in [1, {:g}] | epicenter max rel (median, "
      "[5, 256]) | RMS (mean, [5, 256]) | F_KV share angle / arc (mean) | n without an instance |\n"
      "|---|---|---|---|---|---|---|---|\n",
      n_max);
  for (const Summary& x : summarise(rows, n_max)) {
    s += fmt::format(
        "| {} | {} | {} ({}) | {} | {} | {} | {} | {} |\n", to_string(x.model), to_string(x.source),
        num(x.max_abs_paper), num(x.n_at_max_abs, "{:g}"), num(x.max_abs_wide), pct(x.rel_epi_median), num(x.rms_mean),
        std::isnan(x.kv_share_angle) ? std::string("") : pct(x.kv_share_angle) + " / " + pct(x.kv_share_arc),
        x.unavailable);
  }
  return s;
}

std::string source_distance_markdown(const std::vector<SourceDistanceRow>& rows) {
  struct Agg {
    double n_lo = 1e300, n_hi = -1e300, coeff = 0, func = 0, deg = 0, n_at = 0, tail = 0;
  };
  std::map<std::string, Agg> agg;
  std::vector<std::string> order;
  for (const auto& r : rows) {
    if (!agg.count(r.item)) order.push_back(r.item);
    Agg& a = agg[r.item];
    a.n_lo = std::min(a.n_lo, r.n);
    a.n_hi = std::max(a.n_hi, r.n);
    a.coeff = std::max(a.coeff, r.coeff_rel);
    if (r.function_abs > a.func || r.connect_deg > a.deg) a.n_at = r.n;
    a.func = std::max(a.func, r.function_abs);
    a.deg = std::max(a.deg, r.connect_deg);
    a.tail = std::max(a.tail, r.tail_shift_u);
  }
  std::string s =
      "| source vs exact | n range | max coefficient diff (rel. to largest) | max function abs. diff | max tail "
      "shift (u) | max connect diff (deg) | worst n |\n|---|---|---|---|---|---|---|\n";
  for (const auto& item : order) {
    const Agg& a = agg[item];
    const bool connect = item.rfind("connect", 0) == 0;
    s += fmt::format("| {} | [{:g}, {:g}] | {} | {} | {} | {} | {:g} |\n", item, a.n_lo, a.n_hi,
                     connect ? "" : num(a.coeff, "{:.3g}"), connect ? "" : num(a.func, "{:.3g}"),
                     connect ? "" : num(a.tail, "{:.3g}"), connect ? num(a.deg, "{:.4f}") : "", a.n_at);
  }
  return s;
}

std::string metrics_csv(const std::vector<SweepRow>& rows) {
  std::string s = "model,source,n,max_abs,max_rel_epicenter,rms,kv_share_angle,kv_share_arc,c_at_max_abs\n";
  for (const SweepRow& r : rows) {
    if (!r.metrics) continue;
    const ErrorMetrics& e = *r.metrics;
    s += fmt::format("{},{},{:g},{},{},{},{},{},{}\n", to_string(r.model), to_string(r.source), r.n, csv_num(e.max_abs),
                     csv_num(e.max_rel_epicenter), csv_num(e.rms), e.kv_share_angle ? csv_num(*e.kv_share_angle) : "",
                     e.kv_share_arc ? csv_num(*e.kv_share_arc) : "", csv_num(e.c_at_max_abs));
  }
  return s;
}

std::string source_distance_csv(const std::vector<SourceDistanceRow>& rows) {
  std::string s = "item,n,coeff_rel,function_abs,tail_shift_u,connect_deg\n";
  for (const auto& r : rows) {
    s += fmt::format("{},{:g},{},{},{},{}\n", r.item, r.n, csv_num(r.coeff_rel), csv_num(r.function_abs),
                     csv_num(r.tail_shift_u), csv_num(r.connect_deg));
  }
  return s;
}

std::string curves_csv(const std::vector<double>& ns) {
  std::string s = "n,gamma_rad,c,F_B,F_KV,F_KUB,F_KUB2,F_COMB,schlick,spherical_gaussian\n";
  for (double n : ns) {
    const ModelInstance kv(Model::f_kv, n), kub(Model::f_kub, n), kub2(Model::f_kub2, n), comb(Model::f_comb, n),
        sch(Model::schlick, n), sg(Model::spherical_gaussian, n);
    const double g_end = std::min(std::numbers::pi / 2, 1.3 * angle_from_u(std::min(n, -std::log(1e-4)), n));
    constexpr int kSteps = 2000;
    for (int i = 0; i <= kSteps; ++i) {
      const double g = g_end * i / kSteps, c = std::cos(g);
      s += fmt::format("{:g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", n, g, c,
                       blinn_phong(c, n), kv(c), kub(c), kub2(c), comb(c), sch(c), sg(c));
    }
  }
  return s;
}

std::string connect_csv() {
  std::string s = "n,connect_exact_rad,connect_paper_precise_rad,connect_paper_simplified_rad\n";
  for (int n = 5; n <= 256; ++n) {
    const auto u = connect_u_exact(f_kub2_coefficients(n, CoeffSource::exact));
    s += fmt::format("{},{},{:.17g},{:.17g}\n", n, u ? csv_num(angle_from_u(*u, n)) : "",
                     connect_angle_paper_precise(n), connect_angle_paper_simplified(n));
  }
  return s;
}

std::string near_connect_csv(const std::vector<double>& ns) {
  std::string s = "n,gamma_rad,F_KV,F_KUB2\n";
  for (double n : ns) {
    const ModelInstance kv(Model::f_kv, n), kub2(Model::f_kub2, n);
    const auto u = connect_u_exact(*kub2.cubic());
    if (!u) continue;
    const double g0 = angle_from_u(*u, n);
    for (int i = -400; i <= 400; ++i) {
      const double g = g0 + 0.05 * i / 400.0, c = std::cos(g);
      s += fmt::format("{:g},{:.17g},{:.17g},{:.17g}\n", n, g, kv(c), kub2(c));
    }
  }
  return s;
}

nlohmann::json claims_json(const std::vector<ClaimCheck>& claims) {
  auto j = nlohmann::json::array();
  auto v = [](double x) { return std::isnan(x) ? nlohmann::json(nullptr) : nlohmann::json(x); };
  for (const auto& c : claims) {
    j.push_back({{"figure", c.figure},
                 {"claim", c.claim},
                 {"paper", c.paper},
                 {"measured_exact", v(c.measured)},
                 {"measured_paper_closed_form", v(c.measured_closed_form)},
                 {"measured_paper_fit", v(c.measured_fit)},
                 {"definition", c.definition},
                 {"reproduced", c.reproduced}});
  }
  return j;
}

nlohmann::json model_summary_json(const std::vector<SweepRow>& rows, double n_max) {
  auto j = nlohmann::json::array();
  auto v = [](double x) { return std::isnan(x) ? nlohmann::json(nullptr) : nlohmann::json(x); };
  for (const Summary& x : summarise(rows, n_max)) {
    j.push_back({{"model", to_string(x.model)},
                 {"source", to_string(x.source)},
                 {"max_abs_n5_256", v(x.max_abs_paper)},
                 {"n_at_max_abs", v(x.n_at_max_abs)},
                 {"max_abs_n1_nmax", v(x.max_abs_wide)},
                 {"epicenter_max_rel_median", v(x.rel_epi_median)},
                 {"rms_mean", v(x.rms_mean)},
                 {"kv_share_angle_mean", v(x.kv_share_angle)},
                 {"kv_share_arc_mean", v(x.kv_share_arc)},
                 {"n_without_instance", x.unavailable}});
  }
  return j;
}

}  // namespace fcomb
