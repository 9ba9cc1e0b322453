// What computing one material's coefficients costs on the host (the work a renderer does at scene load).
#pragma once

#include "bench/stats.hpp"
#include "models/model.hpp"

namespace fcomb::bench {

// Nanoseconds to build ModelInstance(model, n, source) and its gpu::LobeParams, over `batches` batches of
// `per_batch` calls each (per-call time per batch; the median is what to quote).
Stats coefficient_cost_ns(Model model, double n, CoeffSource source, int batches = 15, int per_batch = 200);

}  // namespace fcomb::bench
