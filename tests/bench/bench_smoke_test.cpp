// A tiny benchmark run: it runs, its output is well formed, and the kernels computed what they claim. No timing
// is asserted (benchmarks are not tests).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "lavapipe_fixture.hpp"

#include <cmath>
#include <memory>

#include "bench/host_cpu.hpp"
#include "bench/bench_report.hpp"
#include "bench/bench_spirv.hpp"
#include "bench/host_cost.hpp"
#include "bench/opcount.hpp"
#include "bench/throughput.hpp"
#include "models/f_pieces.hpp"
#include "fcomb/vk/device.hpp"
#include "fcomb/vk/instance.hpp"

namespace fcomb::bench {
namespace {

using BenchSmoke = test::LavapipeTest;

TEST_F(BenchSmoke, ThroughputRunsAndComputesTheModels) {
  ThroughputOptions o;
  o.kernels = all_kernels(true);
  o.invocations = 1024;
  o.iterations = 4;
  o.repetitions = 3;
  o.warmup = 1;
  const ThroughputResult r = measure_throughput(*device_, o);
  ASSERT_EQ(r.kernels.size(), o.kernels.size());
  const auto cosines = benchmark_cosines(o.shininess, o.invocations, o.distribution);
  const float step =
      static_cast<float>(0.01 * (1.25 * ModelInstance(Model::f_comb, 80.0).comb()->kub2.u_tail) / 80.0 / 4);
  for (const auto& k : r.kernels) {
    EXPECT_EQ(k.time_ns.count, 3u) << k.kernel.name;
    EXPECT_GT(k.time_ns.median, 0.0) << k.kernel.name;
    EXPECT_TRUE(std::isfinite(k.checksum)) << k.kernel.name;
    EXPECT_GT(k.evaluations_per_second, 0.0) << k.kernel.name;
    // The checksum is the sum over invocations and iterations of the model: recompute it on the CPU.
    if (k.kernel.name == "empty") continue;
    // Every kernel computes its coefficients' model (F_COMB's other forms are F_COMB), except the in-shader fits.
    // F_PIECES computes the fit at 1e-3 (host/bench/throughput.cpp).
    const ModelInstance model = k.kernel.name == "f_comb_fit"
                                    ? ModelInstance(Model::f_comb, 80.0, CoeffSource::paper_fit)
                                : k.kernel.name.starts_with("f_comb_minimax_pp")
                                    ? ModelInstance(Model::f_comb_minimax, 80.0, CoeffSource::per_pixel_fit)
                                    : ModelInstance(k.kernel.coefficients, 80.0);
    const CubicPieces pieces = fit_cubic_pieces(80.0, 1e-3);
    const gpu::LobeParams brdf_block = k.kernel.brdf ? brdf_bench_block(k.kernel.model_id, 80.0) : gpu::LobeParams{};
    auto ref = [&](float c) {
      if (k.kernel.brdf) return brdf_bench_reference(k.kernel.model_id, c, brdf_block);
      return k.kernel.pieces ? cubic_pieces(c, pieces) : model(c);
    };
    double expected = 0.0;
    // Four chains per invocation, offset by quarter steps (shaders/bench/throughput.comp), one pass of 4.
    for (float c0 : cosines) {
      for (int chain = 0; chain < 4; ++chain) expected += ref(c0 - step * (0.25f * static_cast<float>(chain)));
    }
    // A probe is c^n within the fast pow's bound (kFastPowBound, 2.8e-4 absolute), not fast_pow to rounding.
    const double tol = k.kernel.fp16 ? 5e-3 : k.kernel.probe ? 1e-3 : 1e-4;
    EXPECT_NEAR(k.checksum / expected, 1.0, tol) << k.kernel.name;
  }
  const std::string table = throughput_table(r);
  EXPECT_NE(table.find("| f_comb_branch |"), std::string::npos);
  EXPECT_NE(table.find("| f_pieces |"), std::string::npos);
  EXPECT_NE(table.find("| cook_torrance |"), std::string::npos);
  EXPECT_NE(table.find("| low_abc |"), std::string::npos);
}

TEST(BenchBrdf, BlocksCarryTheRendererMappingAndRejectLobeIds) {
  const gpu::LobeParams ct = brdf_bench_block(gpu::kGlslModelCookTorrance, 80.0);
  EXPECT_FLOAT_EQ(ct.cubic[0], static_cast<float>(2.0 / 82.0));  // Beckmann alpha^2 = 2 / (n + 2)
  EXPECT_FLOAT_EQ(ct.cubic[1], 0.04f);
  const gpu::LobeParams abc = brdf_bench_block(gpu::kGlslModelLowAbc, 80.0);
  EXPECT_FLOAT_EQ(abc.cubic[2], 2.0f);  // C = 2
  EXPECT_GT(abc.cubic[0], 0.0f);
  EXPECT_GT(abc.cubic[1], 0.0f);
  // At the mirror-like inputs the BRDF peaks at c = 1 and falls off with c, as the lobe it is mapped from.
  for (const gpu::LobeParams* b : {&ct, &abc}) {
    const int id = b == &ct ? gpu::kGlslModelCookTorrance : gpu::kGlslModelLowAbc;
    EXPECT_GT(brdf_bench_reference(id, 1.0f, *b), brdf_bench_reference(id, 0.99f, *b)) << id;
    EXPECT_GT(brdf_bench_reference(id, 0.99f, *b), brdf_bench_reference(id, 0.95f, *b)) << id;
  }
  EXPECT_THROW(brdf_bench_block(gpu::glsl_model_id(Model::f_comb), 80.0), std::invalid_argument);
  EXPECT_THROW(brdf_bench_reference(0, 1.0f, ct), std::invalid_argument);
}

TEST(BenchOps, CountsComeFromTheSpirv) {
  const OpCounts pow = count_ops(gpu::bench_spirv("opcount_0.spv"));
  const OpCounts comb = count_ops(gpu::bench_spirv("opcount_7.spv"));
  const OpCounts empty = count_ops(gpu::bench_spirv("opcount_100.spv"));
  EXPECT_GE(pow.transcendental, 1);
  EXPECT_EQ(comb.transcendental, 0);
  EXPECT_GE(comb.fma + comb.add_mul, 3);  // at least the three Horner steps
  EXPECT_LT(empty.total(), comb.total());
  // F_PIECES: the index's float-to-int and int-to-float and its integer clamp are counted; the by-value entry
  // point's seven vec4 selects too (each OpSelect once).
  for (const char* spv : {"opcount_110.spv", "opcount_111.spv"}) {
    const OpCounts pieces = count_ops(gpu::bench_spirv(spv));
    EXPECT_GE(pieces.convert, 2) << spv;
    EXPECT_GE(pieces.min_max_clamp, 2) << spv;  // the index clamp and the result clamp
    EXPECT_EQ(pieces.transcendental, 0) << spv;
  }
  EXPECT_GE(count_ops(gpu::bench_spirv("opcount_110.spv")).select, 7);
  EXPECT_THROW(count_ops(std::vector<uint32_t>{1, 2, 3}), std::invalid_argument);
}

TEST(BenchHost, CoefficientCostIsMeasured) {
  const Stats s = coefficient_cost_ns(Model::f_comb, 80.0, CoeffSource::exact, 3, 5);
  EXPECT_EQ(s.count, 3u);
  EXPECT_GT(s.median, 0.0);
}

TEST(BenchStats, QuantilesOfAKnownSample) {
  const Stats s = summarize({5, 1, 4, 2, 3});
  EXPECT_EQ(s.median, 3.0);
  EXPECT_EQ(s.p25, 2.0);
  EXPECT_EQ(s.p75, 4.0);
  EXPECT_EQ(s.min, 1.0);
  EXPECT_EQ(s.max, 5.0);
}

// The CPU kind every bench file records (bench/host_cpu.hpp), from /proc/cpuinfo's first processor.
TEST(BenchHostCpu, KindComesFromTheFlags) {
  const auto dir = std::filesystem::temp_directory_path() / ("fcomb-cpuinfo-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto write = [&](const char* name, const char* text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  const HostCpu avx512 = host_cpu(write("a",
                                        "processor\t: 0\nmodel name\t: AMD EPYC\nflags\t\t: fpu avx2 avx512f "
                                        "avx512vl\nprocessor\t: 1\nflags\t: fpu\n"));
  EXPECT_EQ(avx512.isa, "AVX-512");
  EXPECT_EQ(avx512.vector_registers, 32);
  EXPECT_EQ(avx512.model, "AMD EPYC");
  const HostCpu f_only = host_cpu(write("b", "model name : X\nflags : avx avx2 avx512f\n"));  // F without VL
  EXPECT_EQ(f_only.isa, "AVX2");
  EXPECT_EQ(f_only.vector_registers, 16);
  const HostCpu none = host_cpu((dir / "missing").string());
  EXPECT_EQ(none.model, "unknown");
  EXPECT_EQ(none.vector_registers, 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fcomb::bench
