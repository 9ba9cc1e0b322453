#include "sweep.hpp"

#include <algorithm>
#include <atomic>
#include <thread>

#include "models/domain.hpp"

namespace fcomb {
namespace {

struct Job {
  Model model;
  CoeffSource source;
  double n;
};

}  // namespace

std::vector<SweepRow> sweep_models(const std::vector<double>& ns, unsigned threads) {
  std::vector<Job> jobs;
  for (double n : ns) {
    for (Model m : kAllModels) {
      for (auto s : {CoeffSource::exact, CoeffSource::paper_closed_form, CoeffSource::paper_fit}) {
        if (!supports_source(m, s)) continue;
        // The fits, and F_COMB's paper connect formulas (paired with both paper sources), exist on [5, 256] only.
        const bool paper_range_only = s == CoeffSource::paper_fit || (m == Model::f_comb && s != CoeffSource::exact);
        if (paper_range_only && (n < kPaperFitMinN || n > kPaperFitMaxN)) continue;
        jobs.push_back({m, s, n});
      }
    }
  }
  std::vector<SweepRow> rows(jobs.size());
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i; (i = next.fetch_add(1)) < jobs.size();) {
      const Job& j = jobs[i];
      SweepRow& r = rows[i];
      r.model = j.model;
      r.source = j.source;
      r.n = j.n;
      try {
        const ModelInstance inst(j.model, j.n, j.source);
        r.metrics = measure_error(inst, epicenter_u(j.n));
      } catch (const DomainError& e) {
        r.unavailable = e.what();
      }
    }
  };
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::jthread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  return rows;
}

}  // namespace fcomb
