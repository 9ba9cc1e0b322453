// The benchmark's results as tables and JSON.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/fragment.hpp"
#include "bench/host_cost.hpp"
#include "bench/host_cpu.hpp"
#include "bench/opcount.hpp"
#include "bench/throughput.hpp"

namespace fcomb::bench {

struct ScalingPoint {
  std::string kernel;
  double evaluations = 0.0;
  Stats time_ns;
  double evaluations_per_second = 0.0;
};

struct HostCostRow {
  std::string model;
  std::string source;
  Stats ns;
};

struct BenchReport {
  std::string device, driver;
  HostCpu cpu;                               // the CPU kind a CPU driver's timings belong to
  std::vector<ThroughputResult> throughput;  // one per input distribution
  std::vector<ThroughputResult> per_pixel;   // throughput_pp.comp, coherent inputs: 1 light, then 4 lights
  std::vector<ScalingPoint> scaling;
  std::vector<std::pair<std::string, OpCounts>> op_counts;
  std::vector<HostCostRow> host_cost;
  std::vector<FragmentResult> fragment;          // per scene and model
  std::vector<FragmentResult> render_scaling;    // teapot at several resolutions
  std::vector<FragmentPart> fragment_breakdown;  // per scene: what the pass's time is made of
};

std::string throughput_table(const ThroughputResult& r);  // with r.options.lights > 0: the per-pixel table
std::string op_count_table(const BenchReport& r);
std::string host_cost_table(const BenchReport& r);
std::string scaling_table(const BenchReport& r);
std::string fragment_table(const std::vector<FragmentResult>& rows);
std::string fragment_breakdown_table(const std::vector<FragmentPart>& rows);
nlohmann::json to_json(const BenchReport& r);

}  // namespace fcomb::bench
