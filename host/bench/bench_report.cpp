#include "bench/bench_report.hpp"

#include <fmt/format.h>

namespace fcomb::bench {
namespace {

nlohmann::json stats_json(const Stats& s) {
  return {{"median", s.median}, {"p25", s.p25}, {"p75", s.p75}, {"min", s.min}, {"max", s.max}, {"count", s.count}};
}

const char* name(Distribution d) { return d == Distribution::coherent ? "coherent" : "divergent"; }

}  // namespace

std::string throughput_table(const ThroughputResult& r) {
  const auto& o = r.options;
  if (o.lights > 0) {
    std::string s = fmt::format(
        "per-pixel cost, {} light(s) per pixel, n ~ {:g} per pixel, {} invocations ({}), {} pixels per invocation, "
        "{} repetitions after {} warm-up (per-pixel models: block from n once per pixel, then the lobe per light; "
        "per-material models: the host's block; pow: n per pixel for free):\n\n"
        "| kernel | median time (ms) | IQR (ms) | time / pow, {} light(s) (median [IQR]) | net of loop / pow |\n"
        "|---|---|---|---|---|\n",
        o.lights, o.shininess, o.invocations, name(o.distribution), o.iterations, o.repetitions, o.warmup, o.lights);
    for (const auto& k : r.kernels) {
      s += fmt::format("| {} | {:.3f} | {:.3f}-{:.3f} | {:.3f} [{:.3f}, {:.3f}] | {:.3f} |\n", k.kernel.name,
                       k.time_ns.median * 1e-6, k.time_ns.p25 * 1e-6, k.time_ns.p75 * 1e-6, k.ratio_to_pow.median,
                       k.ratio_to_pow.p25, k.ratio_to_pow.p75, k.net_ratio_to_pow.median);
    }
    return s;
  }
  std::string s = fmt::format(
      "compute throughput, n = {:g}, {} inputs ({}), {} evaluations per invocation, {} repetitions after {} "
      "warm-up:\n\n"
      "| kernel | median time (ms) | IQR (ms) | Gevals/s | time / pow (median [IQR]) | net of loop / pow | note |\n"
      "|---|---|---|---|---|---|---|\n",
      o.shininess, o.invocations, name(o.distribution), o.iterations, o.repetitions, o.warmup);
  for (const auto& k : r.kernels) {
    s += fmt::format("| {} | {:.3f} | {:.3f}-{:.3f} | {:.3f} | {:.3f} [{:.3f}, {:.3f}] | {:.3f} | {} |\n",
                     k.kernel.name, k.time_ns.median * 1e-6, k.time_ns.p25 * 1e-6, k.time_ns.p75 * 1e-6,
                     k.evaluations_per_second * 1e-9, k.ratio_to_pow.median, k.ratio_to_pow.p25, k.ratio_to_pow.p75,
                     k.net_ratio_to_pow.median, k.kernel.note);
  }
  return s;
}

std::string op_count_table(const BenchReport& r) {
  std::string s =
      "| model | add/mul | fma | div | min/max/clamp | transcendental | compare | select | branch | total |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [model, c] : r.op_counts) {
    s += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", model, c.add_mul, c.fma, c.div,
                     c.min_max_clamp, c.transcendental, c.compare, c.select, c.branch, c.total());
  }
  return s;
}

std::string host_cost_table(const BenchReport& r) {
  std::string s = "| model | source | ns per material (median) | IQR |\n|---|---|---|---|\n";
  for (const auto& h : r.host_cost) {
    s += fmt::format("| {} | {} | {:.0f} | {:.0f}-{:.0f} |\n", h.model, h.source, h.ns.median, h.ns.p25, h.ns.p75);
  }
  return s;
}

std::string scaling_table(const BenchReport& r) {
  std::string s = "| kernel | evaluations | median time (ms) | Gevals/s |\n|---|---|---|---|\n";
  for (const auto& p : r.scaling) {
    s += fmt::format("| {} | 2^{:.0f} | {:.3f} | {:.3f} |\n", p.kernel, std::log2(p.evaluations),
                     p.time_ns.median * 1e-6, p.evaluations_per_second * 1e-9);
  }
  return s;
}

std::string fragment_table(const std::vector<FragmentResult>& rows) {
  std::string s =
      "| scene | model | size | GPU time (ms, median) | IQR | time / pow (median [IQR]) | net of the no-specular floor "
      "/ pow (median [IQR]) |\n|---|---|---|---|---|---|---|\n";
  for (const auto& f : rows) {
    s += fmt::format(
        "| {} | {} | {}x{} | {:.3f} | {:.3f}-{:.3f} | {:.3f} [{:.3f}, {:.3f}] | {:.2f} [{:.2f}, {:.2f}] |\n", f.scene,
        f.model, f.width, f.height, f.gpu_ms.median, f.gpu_ms.p25, f.gpu_ms.p75, f.ratio_to_pow.median,
        f.ratio_to_pow.p25, f.ratio_to_pow.p75, f.net_ratio_to_pow.median, f.net_ratio_to_pow.p25,
        f.net_ratio_to_pow.p75);
  }
  return s;
}

std::string fragment_breakdown_table(const std::vector<FragmentPart>& rows) {
  std::string s =
      "| scene | part | size | time (ms, median) | IQR | time / pow's pass (median [IQR]) |\n"
      "|---|---|---|---|---|---|\n";
  for (const auto& f : rows) {
    s += fmt::format("| {} | {} | {}x{} | {:.3f} | {:.3f}-{:.3f} | {:.3f} [{:.3f}, {:.3f}] |\n", f.scene, f.part,
                     f.width, f.height, f.ms.median, f.ms.p25, f.ms.p75, f.ratio_to_pow.median, f.ratio_to_pow.p25,
                     f.ratio_to_pow.p75);
  }
  return s;
}

nlohmann::json to_json(const BenchReport& r) {
  nlohmann::json j = {
      {"device", r.device},
      {"driver", r.driver},
      {"host_cpu", {{"model", r.cpu.model}, {"isa", r.cpu.isa}, {"vector_registers", r.cpu.vector_registers}}}};
  for (const auto& t : r.per_pixel) {
    nlohmann::json jt = {{"lights", t.options.lights},           {"shininess", t.options.shininess},
                         {"invocations", t.options.invocations}, {"pixels_per_invocation", t.options.iterations},
                         {"repetitions", t.options.repetitions}, {"warmup", t.options.warmup}};
    for (const auto& k : t.kernels) {
      jt["kernels"].push_back({{"name", k.kernel.name},
                               {"time_ns", stats_json(k.time_ns)},
                               {"ratio_to_pow", stats_json(k.ratio_to_pow)},
                               {"net_ratio_to_pow", stats_json(k.net_ratio_to_pow)},
                               {"checksum", k.checksum}});
    }
    j["per_pixel"].push_back(jt);
  }
  for (const auto& t : r.throughput) {
    nlohmann::json jt = {{"distribution", name(t.options.distribution)}, {"shininess", t.options.shininess},
                         {"invocations", t.options.invocations},         {"iterations", t.options.iterations},
                         {"repetitions", t.options.repetitions},         {"warmup", t.options.warmup}};
    for (const auto& k : t.kernels) {
      jt["kernels"].push_back({{"name", k.kernel.name},
                               {"note", k.kernel.note},
                               {"fp16", k.kernel.fp16},
                               {"time_ns", stats_json(k.time_ns)},
                               {"ratio_to_pow", stats_json(k.ratio_to_pow)},
                               {"net_ratio_to_pow", stats_json(k.net_ratio_to_pow)},
                               {"evaluations_per_second", k.evaluations_per_second},
                               {"checksum", k.checksum}});
    }
    j["throughput"].push_back(jt);
  }
  for (const auto& p : r.scaling) {
    j["scaling"].push_back({{"kernel", p.kernel},
                            {"evaluations", p.evaluations},
                            {"time_ns", stats_json(p.time_ns)},
                            {"evaluations_per_second", p.evaluations_per_second}});
  }
  for (const auto& [model, c] : r.op_counts) {
    j["op_counts"][model] = {{"add_mul", c.add_mul},
                             {"fma", c.fma},
                             {"div", c.div},
                             {"min_max_clamp", c.min_max_clamp},
                             {"transcendental", c.transcendental},
                             {"compare", c.compare},
                             {"select", c.select},
                             {"branch", c.branch},
                             {"convert", c.convert},
                             {"total", c.total()}};
  }
  auto fragment_json = [](const FragmentResult& f) {
    nlohmann::json t = stats_json(f.gpu_ms);
    for (auto* v : {&t["median"], &t["p25"], &t["p75"], &t["min"], &t["max"]}) *v = v->get<double>() * 1e6;
    return nlohmann::json{{"scene", f.scene},
                          {"name", f.model},
                          {"kernel", f.model},
                          {"width", f.width},
                          {"height", f.height},
                          {"pixels", static_cast<double>(f.width) * f.height},
                          {"time_ns", t},
                          {"ratio_to_pow", stats_json(f.ratio_to_pow)},
                          {"net_ratio_to_pow", stats_json(f.net_ratio_to_pow)}};
  };
  for (const auto& f : r.fragment) j["fragment"].push_back(fragment_json(f));
  for (const auto& f : r.render_scaling) j["render_scaling"].push_back(fragment_json(f));
  for (const auto& f : r.fragment_breakdown) {
    j["fragment_breakdown"].push_back({{"scene", f.scene},
                                       {"part", f.part},
                                       {"width", f.width},
                                       {"height", f.height},
                                       {"ms", stats_json(f.ms)},
                                       {"ratio_to_pow", stats_json(f.ratio_to_pow)}});
  }
  for (const auto& h : r.host_cost) {
    j["host_cost"].push_back({{"model", h.model}, {"source", h.source}, {"ns", stats_json(h.ns)}});
  }
  return j;
}

}  // namespace fcomb::bench
