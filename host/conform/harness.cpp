#include "conform/harness.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>
#include <span>
#include <stdexcept>

#include <fmt/format.h>

#include "analysis/error_metrics.hpp"
#include "conform/tolerance.hpp"
#include "fcomb/vk/buffer.hpp"
#include "fcomb/vk/commands.hpp"
#include "fcomb/vk/pipeline.hpp"
#include "fcomb/vk/shader.hpp"
#include "gpu/embedded_spirv.hpp"
#include "gpu/lobe_params.hpp"
#include "gpu/pieces_params.hpp"
#include "models/blinn_phong.hpp"
#include "models/roughness_mapping.hpp"
#include "models/domain.hpp"
#include "models/lobe_variable.hpp"

namespace fcomb::conform {
namespace {

constexpr uint32_t kSentinel = 0x7fc00001;  // a quiet NaN: a correct kernel never writes NaN
constexpr uint32_t kLocalSize = 64;

struct Bands {
  static constexpr double edges[] = {1, 5, 32, 100, 256, 1000, 10000};
  static std::size_t index(double n) {
    for (std::size_t i = 1; i < std::size(edges) - 1; ++i) {
      if (n < edges[i]) return i - 1;
    }
    return std::size(edges) - 2;
  }
  static std::string name(std::size_t i) {
    const bool last = i + 2 == std::size(edges);
    return fmt::format("[{:g}, {:g}{}", edges[i], edges[i + 1], last ? "]" : ")");
  }
};

// The kernel's inputs for a variant: cosines for fp32, t = 1 - c for fp16 (with float16's hard cases added).
std::vector<float> inputs_for(const Variant& v, const Grid& g) {
  if (v.precision == Precision::fp32) return g.cosines;
  std::vector<float> t;
  for (float c : g.cosines) t.push_back(static_cast<float>(1.0 - static_cast<double>(c)));
  for (float extra : {0x1p-24f, 0x1p-14f, std::numeric_limits<float>::denorm_min()}) t.push_back(extra);
  return t;
}

// The parameter blocks of one variant, one per grid n, as uploaded, and the reference each result is checked
// against. The per-variant hook: everything else in the harness is the same for every variant.
struct Lobes {
  std::vector<std::byte> blocks;  // lobe_count blocks of block_size bytes, in the layout the kernel reads
  std::size_t block_size = 0;
  std::vector<float> ns;
  std::vector<std::function<std::vector<Expected>(std::span<const float>)>> expected;  // acceptable values for an input
  std::string source;
  std::size_t skipped_n = 0;
  const char* kernel = "evaluate.comp.spv";
  std::vector<float> extra_inputs;  // the variant's own hard inputs, appended to the grid's (checked for every lobe)
  bool grid_inputs = true;          // false: the inputs are extra_inputs alone (the BRDFs' cosine 4-tuples)
  std::size_t stride = 1;           // floats per input (BRDFs: 4, a vec4 (N.L, N.V, N.H, V.H))
  std::size_t count() const { return ns.size(); }
  template <typename T>
  void add_block(const T& block) {
    block_size = sizeof(T);
    const auto* b = reinterpret_cast<const std::byte*>(&block);
    blocks.insert(blocks.end(), b, b + sizeof(T));
  }
};

// FcombLobe blocks from the variant's ModelInstance references.
Lobes model_lobes(const Variant& v, const Grid& g, const ConformOptions& o) {
  Lobes l;
  l.kernel = v.precision == Precision::fp32 ? "evaluate.comp.spv" : "evaluate_f16.comp.spv";
  for (float n : g.shininess) {
    auto ref = reference_instance(v, n, o.source);
    if (!ref) {
      ++l.skipped_n;
      continue;
    }
    gpu::LobeParams p = gpu::lobe_params(*ref);
    p.shape[0] = n;  // the fits variant clamps n itself
    p.cubic[1] = static_cast<float>(p.cubic[1] * (1.0 + o.perturb_b1));
    l.source = std::string(to_string(ref->source()));
    l.add_block(p);
    l.ns.push_back(n);
    l.expected.push_back([v, r = std::move(*ref)](std::span<const float> x) { return expected_values(v, r, x[0]); });
  }
  return l;
}

// FcombPieces blocks from F_PIECES fits at the grid's (float) n; perturb_b1 perturbs every piece's t^1 coefficient.
Lobes pieces_lobes(const Grid& g, const ConformOptions& o) {
  Lobes l;
  l.kernel = "evaluate_pieces.comp.spv";
  l.source = "exact";
  for (float n : g.shininess) {
    CubicPieces fit;
    try {
      fit = fit_cubic_pieces(n, kPiecesConformTarget);
    } catch (const DomainError&) {
      ++l.skipped_n;
      continue;
    }
    // Hard inputs: the floats nearest each piece boundary and the tail (u = m u_tail / k), and two neighbours on
    // either side, where the GPU's index may round to the other piece.
    for (int m = 1; m <= fit.k; ++m) {
      const float c0 = static_cast<float>(1.0 - m * (fit.u_tail / fit.k) / fit.n);
      float lo = c0, hi = c0;
      l.extra_inputs.push_back(c0);
      for (int j = 0; j < 2; ++j) {
        lo = std::nextafter(lo, 0.0f);
        hi = std::nextafter(hi, 1.0f);
        l.extra_inputs.push_back(lo);
        l.extra_inputs.push_back(hi);
      }
    }
    gpu::PiecesParams p = gpu::pieces_params(fit);
    for (auto& a : p.coeff) a[1] = static_cast<float>(a[1] * (1.0 + o.perturb_b1));
    l.add_block(p);
    l.ns.push_back(n);
    l.expected.push_back([fit](std::span<const float> x) { return expected_pieces_values(fit, x[0]); });
  }
  return l;
}

// FcombLobe blocks for the BRDFs, the renderer's mapping from each grid n (cook_torrance_from_shininess,
// low_abc_from_shininess; host/bench/kernels.cpp, brdf_bench_block, packs them the same way) with cubic =
// (alpha^2, F0, 0, 0) or (A, B, C, F0); inputs: the cosine 4-tuples of brdf_tuples. perturb_b1 perturbs cubic[1]
// (F0, or B).
Lobes brdf_lobes(const Variant& v, const Grid& g, const ConformOptions& o) {
  Lobes l;
  l.kernel = "evaluate_brdf.comp.spv";
  l.source = "exact";
  l.grid_inputs = false;
  l.stride = 4;
  l.extra_inputs = brdf_tuples();
  for (float n : g.shininess) {
    gpu::LobeParams p{};
    p.shape[0] = n;
    try {
      if (v.glsl_model == gpu::kGlslModelCookTorrance) {
        const CookTorranceParams ct = cook_torrance_from_shininess(n);
        p.cubic[0] = static_cast<float>(ct.alpha2);
        p.cubic[1] = static_cast<float>(ct.f0);
      } else {
        const AbcParams abc = low_abc_from_shininess(n);
        p.cubic[0] = static_cast<float>(abc.a);
        p.cubic[1] = static_cast<float>(abc.b);
        p.cubic[2] = static_cast<float>(abc.c);
        p.cubic[3] = static_cast<float>(abc.f0);
      }
    } catch (const DomainError&) {
      ++l.skipped_n;
      continue;
    }
    // The reference sees the block's float parameters as the mapping gives them (before any fault injection).
    const std::array<float, 4> params{p.cubic[0], p.cubic[1], p.cubic[2], p.cubic[3]};
    p.cubic[1] = static_cast<float>(p.cubic[1] * (1.0 + o.perturb_b1));
    l.add_block(p);
    l.ns.push_back(n);
    l.expected.push_back([v, params](std::span<const float> x) { return expected_brdf_values(v, params, x); });
  }
  return l;
}

std::vector<float> run_kernel(const vk::Device& device, std::span<const uint32_t> spirv, int model,
                              const std::vector<float>& inputs, const Lobes& lobes, bool& inputs_intact) {
  const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  vk::Buffer in = vk::Buffer::device_local(device, inputs.size() * sizeof(float), usage);
  vk::Buffer lob = vk::Buffer::device_local(device, lobes.blocks.size(), usage);
  const std::size_t input_count = inputs.size() / lobes.stride;
  const std::size_t count = input_count * lobes.count();
  vk::Buffer out = vk::Buffer::device_local(device, count * sizeof(float), usage);
  in.upload(device, inputs);
  lob.upload_bytes(device, lobes.blocks.data(), lobes.blocks.size());
  out.fill_words(device, kSentinel);

  const vk::ShaderModule shader(device, std::vector<uint32_t>(spirv.begin(), spirv.end()));
  vk::ComputePipelineDesc desc;
  desc.storage_buffers = 3;
  desc.push_constant_size = 2 * sizeof(uint32_t);
  desc.spec.add(0, static_cast<int32_t>(model)).add(1, kLocalSize);
  vk::ComputePipeline pipeline(device, shader, desc);
  VkDescriptorSet set = pipeline.allocate_set({in, lob, out});
  const uint32_t grid[2] = {static_cast<uint32_t>(input_count), static_cast<uint32_t>(lobes.count())};
  device.submit_and_wait([&](VkCommandBuffer cb) {
    vk::barrier::host_to_compute(cb);
    pipeline.bind(cb, set);
    pipeline.push_constants(cb, grid, sizeof(grid));
    vk::ComputePipeline::dispatch_1d(cb, static_cast<uint32_t>(count), kLocalSize);
    vk::barrier::compute_to_host(cb);
  });
  // The harness must never pass on inputs other than the ones it meant.
  if (in.download<float>(device).size() != inputs.size() ||
      !std::ranges::equal(in.download<uint32_t>(device), inputs, {}, {},
                          [](float f) { return std::bit_cast<uint32_t>(f); })) {
    inputs_intact = false;
  }
  return out.download<float>(device);
}

void keep_worst(std::vector<Offender>& worst, const Offender& o, std::size_t limit) {
  auto excess = [](const Offender& x) { return std::abs(x.gpu - x.expected) / x.tolerance; };
  if (limit == 0) return;
  if (worst.size() < limit) {
    worst.push_back(o);
  } else if (excess(o) > excess(worst.back())) {
    worst.back() = o;
  } else {
    return;
  }
  std::sort(worst.begin(), worst.end(), [&](const Offender& a, const Offender& b) { return excess(a) > excess(b); });
}

VariantResult check_variant(const vk::Device& device, const Variant& v, const Grid& g, const ConformOptions& o,
                            bool& inputs_intact) {
  VariantResult r;
  r.variant = v;
  const bool brdf = v.block == Block::brdf;
  const Lobes lobes = v.block == Block::pieces ? pieces_lobes(g, o) : brdf ? brdf_lobes(v, g, o) : model_lobes(v, g, o);
  r.skipped_n = lobes.skipped_n;
  r.source = lobes.source;
  if (lobes.count() == 0) return r;
  std::vector<float> inputs = lobes.grid_inputs ? inputs_for(v, g) : std::vector<float>{};
  inputs.insert(inputs.end(), lobes.extra_inputs.begin(), lobes.extra_inputs.end());
  const std::size_t input_count = inputs.size() / lobes.stride;
  r.inputs = input_count;
  const auto spirv =
      !o.spirv_override.empty() ? std::span<const uint32_t>(o.spirv_override) : gpu::embedded_spirv(lobes.kernel);
  const std::vector<float> results =
      run_kernel(device, spirv, o.glsl_model_override.value_or(v.glsl_model), inputs, lobes, inputs_intact);
  const std::vector<float>& ns = lobes.ns;

  const bool pow_model = v.reference == Model::blinn_phong || v.reference == Model::phong;
  r.absolute_target_met = true;
  std::vector<BandError> bands(std::size(Bands::edges) - 1);
  std::vector<double> sq(bands.size(), 0.0);
  std::vector<std::size_t> sq_count(bands.size(), 0);
  for (std::size_t li = 0; li < lobes.count(); ++li) {
    const double epi_u = epicenter_u(ns[li]);
    const std::size_t band = Bands::index(ns[li]);
    for (std::size_t xi = 0; xi < input_count; ++xi) {
      const float gpu = results[li * input_count + xi];
      const std::span<const float> x(inputs.data() + xi * lobes.stride, lobes.stride);
      ++r.checked;
      if (std::bit_cast<uint32_t>(gpu) == kSentinel) {
        ++r.unwritten;
        continue;
      }
      if (!std::isfinite(gpu)) {
        ++r.non_finite;
        continue;
      }
      if (gpu < 0.0f || (gpu > 1.0f && !brdf)) ++r.out_of_range;  // a BRDF is only >= 0 (1/sr, up to ~1e10)
      const auto expected = lobes.expected[li](x);
      double best_ratio = 1e300;
      const Expected* best = nullptr;
      for (const Expected& e : expected) {
        const double ratio = std::abs(gpu - e.value) / e.tolerance;
        if (ratio < best_ratio) {
          best_ratio = ratio;
          best = &e;
        }
      }
      r.max_tolerance_ratio = std::max(r.max_tolerance_ratio, best_ratio);
      if (expected.size() > 1) ++r.either_side;
      if (best_ratio <= 1.0 && std::abs(gpu - expected[0].value) > expected[0].tolerance) ++r.other_side;
      if (best_ratio > 1.0) {
        ++r.failures;
        Offender off{x[brdf ? 2 : 0], ns[li], gpu, best->value, best->tolerance};
        if (brdf) off.tuple.assign(x.begin(), x.end());
        keep_worst(r.worst, off, o.worst);
      }
      if (expected.size() == 1) {
        r.max_abs_vs_reference = std::max(r.max_abs_vs_reference, std::abs(gpu - expected[0].value));
        if (expected[0].value > 0x1p-100) {
          r.max_rel_vs_reference =
              std::max(r.max_rel_vs_reference, std::abs(gpu - expected[0].value) / expected[0].value);
        }
      }
      if (brdf) continue;  // no approximation error: a BRDF is not an approximation of c^n
      // The approximation error, measured on what the GPU returned, against c^n at the n asked for (the fits
      // variant clamps n to [5, 256] internally; that is part of its error here).
      const double n_asked = ns[li];
      const double c = reference_cosine(v, inputs[xi]), exact = blinn_phong(c, n_asked), u = lobe_u(c, n_asked);
      const double err = std::abs(gpu - exact);
      BandError& b = bands[band];
      b.max_abs = std::max(b.max_abs, err);
      if (u <= epi_u && exact > 0.0) b.max_rel_epicenter = std::max(b.max_rel_epicenter, err / exact);
      if (u <= std::min(n_asked, 10.0)) {
        sq[band] += err * err;
        ++sq_count[band];
      }
    }
  }
  if (v.precision == Precision::fp32 && !pow_model && !brdf)
    r.absolute_target_met = r.max_abs_vs_reference <= kAbsoluteTarget;
  for (std::size_t i = 0; i < bands.size(); ++i) {
    if (sq_count[i] == 0) continue;
    bands[i].band = Bands::name(i);
    bands[i].rms = std::sqrt(sq[i] / static_cast<double>(sq_count[i]));
    r.bands.push_back(bands[i]);
  }
  return r;
}

}  // namespace

bool ConformReport::passed() const {
  if (!inputs_intact || results.empty()) return false;
  return std::ranges::all_of(results, [](const VariantResult& r) { return r.passed(); });
}

ConformReport run_conformance(const vk::Device& device, const ConformOptions& o) {
  const Grid grid = make_grid(o.cosine_count, o.shininess_count);
  const bool fp16 = device.enabled_features().shader_float16;
  std::vector<Variant> variants;
  ConformReport report;
  if (o.variants.empty()) {
    variants = all_variants(fp16);
    if (!fp16) report.skipped_variants.push_back("*_f16: the device has no shaderFloat16");
  } else {
    for (const auto& name : o.variants) {
      auto v = find_variant(name, true);
      if (!v) throw std::invalid_argument(fmt::format("unknown conformance variant '{}'", name));
      if (v->precision == Precision::fp16 && !fp16) {
        report.skipped_variants.push_back(name + ": the device has no shaderFloat16");
        continue;
      }
      variants.push_back(*v);
    }
  }
  report.device = device.info().name;
  report.driver = device.info().driver_info;
  report.cosines = grid.cosines.size();
  report.shininess = grid.shininess.size();
  for (const Variant& v : variants) report.results.push_back(check_variant(device, v, grid, o, report.inputs_intact));
  return report;
}

}  // namespace fcomb::conform
