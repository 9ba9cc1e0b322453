#include "bench/host_cost.hpp"

#include <chrono>
#include <vector>

#include "gpu/lobe_params.hpp"

namespace fcomb::bench {

Stats coefficient_cost_ns(Model model, double n, CoeffSource source, int batches, int per_batch) {
  std::vector<double> samples;
  volatile float sink = 0.0f;  // keeps the work observable
  for (int b = 0; b < batches; ++b) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < per_batch; ++i) {
      // Vary n by a hair so no call can reuse the previous one's result.
      const gpu::LobeParams p = gpu::lobe_params(ModelInstance(model, n * (1.0 + 1e-9 * i), source));
      sink = sink + p.shape[1];
    }
    const auto t1 = std::chrono::steady_clock::now();
    samples.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / per_batch);
  }
  return summarize(samples);
}

}  // namespace fcomb::bench
