#include "bench/throughput.hpp"

#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>

#include <fmt/format.h>

#include "bench/bench_spirv.hpp"
#include "fcomb/vk/buffer.hpp"
#include "fcomb/vk/commands.hpp"
#include "fcomb/vk/pipeline.hpp"
#include "fcomb/vk/queries.hpp"
#include "fcomb/vk/shader.hpp"
#include "gpu/lobe_params.hpp"
#include "gpu/pieces_params.hpp"
#include "models/f_pieces.hpp"
#include "models/roughness_mapping.hpp"

namespace fcomb::bench {
namespace {

constexpr uint32_t kLocalSize = 64;

struct Prepared {
  Kernel kernel;
  std::unique_ptr<vk::Buffer> lobe;
  std::unique_ptr<vk::ShaderModule> shader;
  std::unique_ptr<vk::ComputePipeline> pipeline;
  VkDescriptorSet set = VK_NULL_HANDLE;
};

}  // namespace

std::vector<float> benchmark_cosines(double shininess, uint32_t count, Distribution d) {
  const ModelInstance comb(Model::f_comb, shininess);
  const double u_max = 1.25 * comb.comb()->kub2.u_tail;
  std::vector<float> c(count);
  for (uint32_t i = 0; i < count; ++i) c[i] = static_cast<float>(1.0 - (u_max * i / count) / shininess);
  if (d == Distribution::divergent) std::shuffle(c.begin(), c.end(), std::mt19937(12345));
  return c;
}

ThroughputResult measure_throughput(const vk::Device& device, const ThroughputOptions& o) {
  if (o.invocations == 0 || o.iterations == 0 || o.repetitions == 0) throw std::invalid_argument("bench: zero count");
  if (o.lights != 0 && o.lights != 1 && o.lights != 4) throw std::invalid_argument("bench: lights must be 0, 1 or 4");
  auto index_of = [&](const char* name) {
    for (std::size_t i = 0; i < o.kernels.size(); ++i) {
      if (o.kernels[i].name == name) return i;
    }
    throw std::invalid_argument(fmt::format("bench: the kernel set must include {}", name));
  };
  const std::size_t pow_i = index_of("blinn_phong"), empty_i = index_of("empty");

  const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  const std::vector<float> cosines = benchmark_cosines(o.shininess, o.invocations, o.distribution);
  vk::Buffer in = vk::Buffer::device_local(device, cosines.size() * sizeof(float), usage);
  in.upload(device, cosines);
  vk::Buffer out = vk::Buffer::device_local(device, o.invocations * sizeof(float) * o.kernels.size(), usage);
  // Drift: over all iterations u moves by 1 % of the range, so the inputs stay where they were put.
  const float step = static_cast<float>(0.01 * (1.25 * ModelInstance(Model::f_comb, o.shininess).comb()->kub2.u_tail) /
                                        o.shininess / o.iterations);

  std::vector<Prepared> prepared;
  for (const Kernel& k : o.kernels) {
    Prepared p;
    p.kernel = k;
    if (k.pieces) {
      const gpu::PiecesParams block = gpu::pieces_params(fit_cubic_pieces(o.shininess, 1e-3));
      p.lobe = std::make_unique<vk::Buffer>(vk::Buffer::device_local(device, sizeof(block), usage));
      p.lobe->upload(device, std::vector<gpu::PiecesParams>{block});
    } else {
      const gpu::LobeParams lobe = k.brdf ? brdf_bench_block(k.model_id, o.shininess)
                                          : gpu::lobe_params(ModelInstance(k.coefficients, o.shininess));
      p.lobe = std::make_unique<vk::Buffer>(vk::Buffer::device_local(device, sizeof(lobe), usage));
      p.lobe->upload(device, std::vector<gpu::LobeParams>{lobe});
    }
    const auto spirv = gpu::bench_spirv(o.lights > 0 ? "throughput_pp.comp.spv"
                                        : k.pieces   ? "throughput_pieces.comp.spv"
                                        : k.fp16     ? "throughput_f16.comp.spv"
                                                     : "throughput.comp.spv");
    p.shader = std::make_unique<vk::ShaderModule>(device, std::vector<uint32_t>(spirv.begin(), spirv.end()));
    vk::ComputePipelineDesc desc;
    desc.storage_buffers = 3;
    desc.push_constant_size = 12;
    desc.spec.add(0, static_cast<int32_t>(k.model_id)).add(1, kLocalSize).add(2, static_cast<int32_t>(o.iterations));
    if (o.lights > 0) desc.spec.add(3, static_cast<int32_t>(o.lights));
    p.pipeline = std::make_unique<vk::ComputePipeline>(device, *p.shader, desc);
    const VkDeviceSize offset = prepared.size() * o.invocations * sizeof(float);
    p.set =
        p.pipeline->allocate_set({in, *p.lobe, vk::BufferRange(out.handle(), offset, o.invocations * sizeof(float))});
    prepared.push_back(std::move(p));
  }

  const std::size_t kn = prepared.size();
  vk::TimestampQueries queries(device, static_cast<uint32_t>(2 * kn));
  std::vector<std::vector<double>> times(kn);
  struct Push {
    uint32_t count;
    float step;
    float n_step;  // throughput_pp.comp: n drifts by 0.1 % over the iterations (unused by the other kernels)
  } push{o.invocations, step, static_cast<float>(1e-3 / o.iterations)};
  for (uint32_t rep = 0; rep < o.warmup + o.repetitions; ++rep) {
    if (o.progress) {
      o.progress(fmt::format("{} repetition {}/{}", rep < o.warmup ? "warm-up" : "timed",
                             rep < o.warmup ? rep + 1 : rep - o.warmup + 1, rep < o.warmup ? o.warmup : o.repetitions));
    }
    // Rotate the order each repetition so no kernel always runs first (cold caches) or last.
    std::vector<std::size_t> order(kn);
    std::iota(order.begin(), order.end(), 0);
    std::rotate(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(rep % kn), order.end());
    device.submit_and_wait([&](VkCommandBuffer cb) {
      queries.reset(cb);
      for (std::size_t k : order) {
        vk::barrier::compute_to_compute(cb);
        queries.write(cb, static_cast<uint32_t>(2 * k), VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT);
        prepared[k].pipeline->bind(cb, prepared[k].set);
        prepared[k].pipeline->push(cb, push);
        vk::ComputePipeline::dispatch_1d(cb, o.invocations, kLocalSize);
        queries.write(cb, static_cast<uint32_t>(2 * k + 1), VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
      }
      vk::barrier::compute_to_host(cb);
    });
    if (rep < o.warmup) continue;
    const auto ticks = queries.read_ticks();
    for (std::size_t k = 0; k < kn; ++k) {
      times[k].push_back(queries.elapsed_ns(ticks, static_cast<uint32_t>(2 * k), static_cast<uint32_t>(2 * k + 1)));
    }
  }

  ThroughputResult result;
  result.options = o;
  const std::vector<float> sums = out.download<float>(device);
  for (std::size_t k = 0; k < kn; ++k) {
    KernelResult r;
    r.kernel = prepared[k].kernel;
    r.time_ns = summarize(times[k]);
    std::vector<double> ratio, net;
    for (std::size_t rep = 0; rep < times[k].size(); ++rep) {
      ratio.push_back(times[k][rep] / times[pow_i][rep]);
      net.push_back((times[k][rep] - times[empty_i][rep]) / (times[pow_i][rep] - times[empty_i][rep]));
    }
    r.ratio_to_pow = summarize(ratio);
    r.net_ratio_to_pow = summarize(net);
    r.evaluations_per_second = static_cast<double>(o.invocations) * o.iterations / (r.time_ns.median * 1e-9);
    for (uint32_t i = 0; i < o.invocations; ++i) r.checksum += sums[k * o.invocations + i];
    result.kernels.push_back(r);
  }
  return result;
}

}  // namespace fcomb::bench
