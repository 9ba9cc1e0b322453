// The exported BRDF Explorer GLSL computes each model's coefficients from n in float; how close is that to the
// host's double-precision model? The shader section fcomb export-brdf writes is wrapped in a compute kernel
// (BRDF Explorer's uniforms as a std140 block), compiled with glslc at test time and run on lavapipe with
// validation; its fcomb_bx_specular(c, n) (what BRDF() calls) and fcomb_bx_lobe(n) (the parameter block) are
// compared with fcomb::ModelInstance(model, n, exact) and fcomb::gpu::lobe_params.
//
// Three measures per model, over n log-spaced in [min_n, 10000] plus the integers 1..20, 80, 256 and 1000, and
// c crowded into each lobe (u = n (1 - c) log-spaced on [1e-4, min(n, 30)]) plus c uniform on [0, 1]:
//   value: max |F_glsl(c) - F_host(c)| over all samples;
//   cuts: max |u_cut_glsl - u_cut_host| (u_tail for n >= 3.5, u_connect / u_junction); `value` accepts either
//         side's value for samples between the two cuts, as fcomb conform does;
//   block: max |b_k glsl - b_k host| over the four cubic coefficients, against the host block's own float
//         rounding.
// The bounds asserted are the measured values with margin (printed, and quoted in docs/rendering.md).
// The paper's sources (export-brdf --source) are measured the same way against the host's model for that source,
// over their own n range ([5, 256] where the paper's fits or junction formulas are used).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "export/brdf_export.hpp"
#include "fcomb/vk/vk.hpp"
#include "gpu/lobe_params.hpp"
#include "models/model.hpp"

namespace fcomb {
// Test names and failure messages show the model's name.
inline void PrintTo(Model m, std::ostream* os) { *os << to_string(m); }
}  // namespace fcomb

namespace {

using fcomb::Model;

struct Sample {
  float c, n, slot, pad;
};
struct Block {
  float cubic[4], epicenter[4], shape[4];
};
struct BrdfUniforms {  // std140: float n; bool divide_by_NdotL, normalized, show_error
  float n;
  uint32_t divide_by_ndotl, normalized, show_error;
};

std::string kernel_source(Model m, const fcomb::brdf::Source& source) {
  std::string s = "#version 450\nlayout(local_size_x = 64) in;\n";
  s += "// BRDF Explorer's uniforms; Vulkan has no loose uniforms, an anonymous block keeps the bare names.\n";
  s += "layout(std140, binding = 3) uniform BrdfExplorerParameters {\n";
  fcomb::brdf::ExportOptions options;
  options.source = source;
  for (const auto& p : fcomb::brdf::parameters(m, options)) {
    s += fmt::format("    {} {};\n", p.type, p.name);
  }
  s += "};\n\n";
  s += fcomb::brdf::shader_source(m, source);
  s += R"(
layout(std430, binding = 0) readonly buffer Inputs { vec4 inputs[]; };  // c, n, block slot (< 0: none), 0
layout(std430, binding = 1) writeonly buffer Values { float values[]; };
layout(std430, binding = 2) writeonly buffer Blocks { FcombBxLobe blocks[]; };
void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= uint(inputs.length())) return;
    vec4 x = inputs[i];
    values[i] = fcomb_bx_specular(x.x, x.y);
    if (x.z >= 0.0) blocks[uint(x.z)] = fcomb_bx_lobe(x.y);
}
)";
  return s;
}

std::vector<uint32_t> compile(Model m, const fcomb::brdf::Source& source) {
  const std::filesystem::path dir = std::filesystem::current_path() / "brdf_kernels";
  std::filesystem::create_directories(dir);
  const std::string stem = fcomb::brdf::file_name(m, source);
  const auto src = dir / fmt::format("{}.comp", stem);
  const auto spv = dir / fmt::format("{}.comp.spv", stem);
  std::ofstream(src) << kernel_source(m, source);
  std::filesystem::remove(spv);
  const std::string cmd =
      fmt::format("\"{}\" --target-env=vulkan1.1 -o \"{}\" \"{}\" && \"{}\" --target-env vulkan1.1 \"{}\"", FCOMB_GLSLC,
                  spv.string(), src.string(), FCOMB_SPIRV_VAL, spv.string());
  if (std::system(cmd.c_str()) != 0) {
    ADD_FAILURE() << "compiling " << src << " failed: " << cmd;
    return {};
  }
  return fcomb::vk::load_spirv(spv);
}

std::vector<double> shininess_grid(Model m, const fcomb::brdf::Source& source) {
  const double lo = fcomb::brdf::min_n(m, source), hi = fcomb::brdf::max_n(m, source);
  std::vector<double> ns;
  constexpr int kLog = 240;
  for (int i = 0; i <= kLog; ++i) ns.push_back(lo * std::pow(hi / lo, static_cast<double>(i) / kLog));
  for (double n : {1.0,  2.0,  3.0,  4.0,  5.0,  6.0,  7.0, 8.0, 9.0, 10.0, 11.0, 12.0,  13.0,  14.0,
                   15.0, 16.0, 17.0, 18.0, 19.0, 20.0, 2.5, 2.9, 3.5, 3.7,  80.0, 256.0, 1000.0}) {
    if (n >= lo && n <= hi) ns.push_back(n);
  }
  for (double& n : ns) n = static_cast<float>(n);  // what the shader gets
  return ns;
}

std::vector<float> cosines(double n) {
  std::vector<float> cs;
  constexpr int kLobe = 256, kUniform = 128;
  const double u_hi = std::min(n, 30.0);
  for (int i = 0; i < kLobe; ++i) {
    const double u = 1e-4 * std::pow(u_hi / 1e-4, static_cast<double>(i) / (kLobe - 1));
    cs.push_back(static_cast<float>(1.0 - u / n));
  }
  for (int i = 0; i <= kUniform; ++i) cs.push_back(static_cast<float>(static_cast<double>(i) / kUniform));
  return cs;
}

// The host's cuts: the tail and (F_COMB, minimax) the junction.
struct Cuts {
  double tail, junction;
};
Cuts host_cuts(const fcomb::ModelInstance& inst) {
  if (const auto* k = inst.cubic()) return {k->u_tail, -1.0};
  if (const auto* p = inst.comb()) return {p->kub2.u_tail, p->u_connect};
  if (const auto* x = inst.minimax()) return {x->u_tail, x->u_junction};
  return {inst.n(), -1.0};
}

// The values on either side of a cut at c: past the tail 0 or the polynomial continued; at the junction the
// peak polynomial or the falloff cubic.
std::vector<double> side_values(const fcomb::ModelInstance& inst, double c, bool tail, bool junction) {
  const double n = inst.n(), u = n * (1.0 - std::clamp(c, 0.0, 1.0));
  auto cubic = [u](const std::array<double, 4>& b) {
    return std::clamp(b[0] + u * (b[1] + u * (b[2] + u * b[3])), 0.0, 1.0);
  };
  std::vector<double> v;
  if (tail) v.push_back(0.0);
  if (const auto* k = inst.cubic()) {
    if (tail) v.push_back(cubic(k->b));
  } else if (const auto* p = inst.comb()) {
    if (tail || junction) v.push_back(cubic(p->kub2.b));
    if (junction) v.push_back(fcomb::ModelInstance(fcomb::Model::f_kv, n)(c));
  } else if (const auto* x = inst.minimax()) {
    if (tail || junction) v.push_back(cubic(x->b));
    if (junction) v.push_back(std::clamp(1.0 + u * (x->q[1] + u * x->q[2]), 0.0, 1.0));
  }
  return v;
}

struct Measured {
  double value = 0.0, value_n = 0.0, value_c = 0.0;  // worst value difference and where
  double value_slider = 0.0;                         // the same over the slider's n range [min_n, 1000]
  double tail = 0.0, junction = 0.0, tail_n = 0.0, junction_n = 0.0;
  double block = 0.0, block_n = 0.0, block_rounding = 0.0;  // |b_glsl - b_host|, |float(b_host) - b_host|
  std::size_t samples = 0, at_cuts = 0;
};

template <typename Param>
class BrdfPrecisionBase : public ::testing::TestWithParam<Param> {
 protected:
  static void SetUpTestSuite() {
    fcomb::vk::InstanceOptions options;
    options.validation = true;
    instance_.emplace(options);
    log_ = instance_->shared_log();
    fcomb::vk::DeviceOptions device_options;
    if (const char* s = std::getenv("FCOMB_VK_TEST_DEVICE")) device_options.selector = s;
    device_.emplace(*instance_, device_options);
  }
  static void TearDownTestSuite() {
    device_.reset();
    instance_.reset();
    EXPECT_EQ(log_->count(), 0u) << log_->summary();
  }

  Measured measure(Model m, const fcomb::brdf::Source& source = {}) {
    const auto words = compile(m, source);
    if (words.empty()) return {};
    const auto ns = shininess_grid(m, source);
    std::vector<Sample> in;
    std::vector<std::size_t> first;  // first sample of each n
    for (std::size_t j = 0; j < ns.size(); ++j) {
      first.push_back(in.size());
      const auto cs = cosines(ns[j]);
      for (std::size_t k = 0; k < cs.size(); ++k) {
        in.push_back({cs[k], static_cast<float>(ns[j]), k == 0 ? static_cast<float>(j) : -1.0f, 0.0f});
      }
    }
    first.push_back(in.size());

    auto& dev = *device_;
    const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    auto in_buf = fcomb::vk::Buffer::host_visible(dev, in.size() * sizeof(Sample), storage);
    auto val_buf = fcomb::vk::Buffer::host_visible(dev, in.size() * sizeof(float), storage);
    auto blk_buf = fcomb::vk::Buffer::host_visible(dev, ns.size() * sizeof(Block), storage);
    auto uni_buf = fcomb::vk::Buffer::host_visible(dev, sizeof(BrdfUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    in_buf.write(in);
    val_buf.fill(uint32_t{0x7fc00001});
    blk_buf.fill(uint32_t{0x7fc00001});
    const BrdfUniforms uniforms{80.0f, 1u, 0u, 0u};
    uni_buf.write_bytes(&uniforms, sizeof(uniforms));

    fcomb::vk::ShaderModule shader(dev, std::span<const uint32_t>(words));
    fcomb::vk::ComputePipelineDesc desc;
    desc.storage_buffers = 3;
    desc.uniform_buffers = 1;
    fcomb::vk::ComputePipeline pipeline(dev, shader, desc);
    VkDescriptorSet set = pipeline.allocate_set({in_buf, val_buf, blk_buf}, {uni_buf});
    const auto count = static_cast<uint32_t>(in.size());
    dev.submit_and_wait([&](VkCommandBuffer cb) {
      fcomb::vk::barrier::host_to_compute(cb);
      pipeline.bind(cb, set);
      fcomb::vk::ComputePipeline::dispatch_1d(cb, count, 64);
      fcomb::vk::barrier::compute_to_host(cb);
    });
    const auto values = val_buf.read<float>();
    const auto blocks = blk_buf.read<Block>();

    Measured r;
    for (std::size_t j = 0; j < ns.size(); ++j) {
      const double n = ns[j];
      const fcomb::ModelInstance inst(m, n, source.coeffs, source.connect);
      const Block& g = blocks[j];
      const Cuts h = host_cuts(inst);
      const Cuts gc{g.shape[1], m == Model::f_kv ? -1.0 : static_cast<double>(g.shape[2])};
      if (inst.cubic() || inst.comb() || inst.minimax()) {
        const auto host_block = fcomb::gpu::lobe_params(inst);
        const std::array<double, 4> b_host = inst.cubic()  ? inst.cubic()->b
                                             : inst.comb() ? inst.comb()->kub2.b
                                                           : inst.minimax()->b;
        for (int k = 0; k < 4; ++k) {
          const double db = std::abs(g.cubic[k] - b_host[static_cast<std::size_t>(k)]);
          if (!(db <= r.block)) r.block = std::isnan(db) ? 1e9 : db, r.block_n = n;
          r.block_rounding =
              std::max(r.block_rounding, std::abs(host_block.cubic[k] - b_host[static_cast<std::size_t>(k)]));
        }
        // Below n ~ 3.5 the tail is a zero or a minimum barely above 0, where p is flat and its position ill-
        // conditioned (the values there agree, see `value`): the cut positions are compared from 3.5 up.
        if (n >= 3.5 && std::abs(gc.tail - h.tail) > r.tail) r.tail = std::abs(gc.tail - h.tail), r.tail_n = n;
        if (h.junction >= 0.0 && std::abs(gc.junction - h.junction) > r.junction) {
          r.junction = std::abs(gc.junction - h.junction), r.junction_n = n;
        }
      }
      for (std::size_t i = first[j]; i < first[j + 1]; ++i) {
        const double c = in[i].c, u = n * (1.0 - std::clamp(c, 0.0, 1.0));
        ++r.samples;
        auto near = [&](double a, double b) {
          if (a < 0.0 && b < 0.0) return false;
          const double slack = 4e-7 * std::max(1.0, u);
          return u >= std::min(a, b) - slack && u <= std::max(a, b) + slack;
        };
        double d = std::abs(values[i] - inst(c));
        // Between the host's cut and the shader's, the other side's value is right too.
        const bool at_tail = near(h.tail, gc.tail), at_junction = h.junction >= 0.0 && near(h.junction, gc.junction);
        if (at_tail || at_junction) {
          ++r.at_cuts;
          for (double alt : side_values(inst, c, at_tail, at_junction)) d = std::min(d, std::abs(values[i] - alt));
        }
        if (!(d <= r.value)) {  // NaN counts as worst
          r.value = std::isnan(d) ? 1e9 : d;
          r.value_n = n;
          r.value_c = c;
        }
        if (n <= 1000.0) r.value_slider = std::max(r.value_slider, std::isnan(d) ? 1e9 : d);
      }
    }
    const std::string label = source.coeffs == fcomb::CoeffSource::exact && !source.connect
                                  ? std::string(fcomb::to_string(m))
                                  : fcomb::brdf::file_name(m, source);
    fmt::print(
        "{:>15}: value {:.2e} (n = {:.4g}, c = {:.9g}), slider range {:.2e}; tail {:.2e} (n = {:.4g}), "
        "junction {:.2e} (n = {:.4g}); cubic coefficients {:.2e} (n = {:.4g}; host block's float rounding {:.2e}); "
        "{} samples, {} between cuts\n",
        label, r.value, r.value_n, r.value_c, r.value_slider, r.tail, r.tail_n, r.junction, r.junction_n, r.block,
        r.block_n, r.block_rounding, r.samples, r.at_cuts);
    return r;
  }

  static std::optional<fcomb::vk::Instance> instance_;
  static std::optional<fcomb::vk::Device> device_;
  static std::shared_ptr<fcomb::vk::MessageLog> log_;
};

template <typename Param>
std::optional<fcomb::vk::Instance> BrdfPrecisionBase<Param>::instance_;
template <typename Param>
std::optional<fcomb::vk::Device> BrdfPrecisionBase<Param>::device_;
template <typename Param>
std::shared_ptr<fcomb::vk::MessageLog> BrdfPrecisionBase<Param>::log_;

using BrdfPrecision = BrdfPrecisionBase<Model>;

// Bounds: the measured values on lavapipe with 2-3x margin (see the printed line).
struct Bound {
  double value, tail, junction, block;
};
// Measured (lavapipe, Mesa 22.3.6): value 9.1e-8 / 4.0e-7 / 1.1e-6 / 4.2e-7 / 7.1e-7; tail 4.3e-6 (F_KUB),
// 1.1e-5 (F_KUB2, F_COMB), 7.2e-7 (minimax); junction 2.2e-6 (F_COMB), 1.8e-7 (minimax); cubic coefficients
// 1.7e-6, 6.0e-6, 6.0e-6, 1.4e-7 (at n ~ 1, where F_KUB2's nodes crowd towards c = 0).
const std::map<Model, Bound> kBounds{
    {Model::f_kv, {2e-7, 0.0, 0.0, 0.0}},
    {Model::f_kub, {1e-6, 1e-5, 0.0, 4e-6}},
    {Model::f_kub2, {2.5e-6, 3e-5, 0.0, 1.5e-5}},
    {Model::f_comb, {1e-6, 3e-5, 5e-6, 1.5e-5}},
    {Model::f_comb_minimax, {1.5e-6, 2e-6, 5e-7, 5e-7}},
};

TEST_P(BrdfPrecision, ExportedMathMatchesHost) {
  const Model m = GetParam();
  const Measured r = measure(m);
  const Bound& b = kBounds.at(m);
  EXPECT_GT(r.samples, 10000u);
  EXPECT_LE(r.value, b.value) << "at n = " << r.value_n << ", c = " << r.value_c;
  EXPECT_LE(r.tail, b.tail) << "at n = " << r.tail_n;
  EXPECT_LE(r.junction, b.junction) << "at n = " << r.junction_n;
  EXPECT_LE(r.block, b.block);
  // The samples skipped at cuts stay a small share: cuts agree to the rounding of u.
  EXPECT_LT(r.at_cuts, r.samples / 100);
}

INSTANTIATE_TEST_SUITE_P(Models, BrdfPrecision,
                         ::testing::Values(Model::f_kv, Model::f_kub, Model::f_kub2, Model::f_comb,
                                           Model::f_comb_minimax),
                         [](const ::testing::TestParamInfo<Model>& p) {
                           return std::string(fcomb::to_string(p.param));
                         });

// The paper's sources: the same three measures against ModelInstance(model, n, source, connect).
struct SourceCase {
  Model model;
  fcomb::brdf::Source source;
  Bound bound;
};
void PrintTo(const SourceCase& c, std::ostream* os) { *os << fcomb::brdf::file_name(c.model, c.source); }

using BrdfSourcePrecision = BrdfPrecisionBase<SourceCase>;

TEST_P(BrdfSourcePrecision, ExportedMathMatchesHost) {
  const SourceCase& c = GetParam();
  const Measured r = measure(c.model, c.source);
  EXPECT_GT(r.samples, 10000u);
  EXPECT_LE(r.value, c.bound.value) << "at n = " << r.value_n << ", c = " << r.value_c;
  EXPECT_LE(r.tail, c.bound.tail) << "at n = " << r.tail_n;
  EXPECT_LE(r.junction, c.bound.junction) << "at n = " << r.junction_n;
  EXPECT_LE(r.block, c.bound.block);
  EXPECT_LT(r.at_cuts, r.samples / 100);
}

using fcomb::CoeffSource;
using fcomb::ConnectSource;
// Measured (lavapipe, Mesa 22.3.6), value / tail / junction / cubic coefficients: F_KUB closed form 1.6e-5 /
// 4.3e-6 / - / 1.6e-5 and F_KUB2 closed form 1.8e-5 / 1.1e-5 / - / 1.8e-5, both at n ~ 1e4 and from the host's side
// (its literal closed form cancels in double there; over the slider's [1, 1000] 4.0e-7 and 1.1e-6); F_KUB2 fit
// 3.5e-7 / 1.2e-6 / - / 8.0e-8; F_COMB closed form (precise junction) 3.2e-7 / 1.3e-6 / 4.5e-5 (n ~ 244: cos
// connect in float, u = n (1 - x)) / 2.0e-7; F_COMB fit 3.5e-7 / 1.2e-6 / 1.8e-7 / 8.0e-8, with the exact junction
// 2.7e-7 junction; F_COMB exact with the simplified junction 3.2e-7 / 1.3e-6 / 1.8e-7 / 2.0e-7. Bounds: 2-3x.
INSTANTIATE_TEST_SUITE_P(
    Sources, BrdfSourcePrecision,
    ::testing::Values(
        SourceCase{Model::f_kub, {CoeffSource::paper_closed_form, {}}, {4e-5, 1e-5, 0.0, 4e-5}},
        SourceCase{Model::f_kub2, {CoeffSource::paper_closed_form, {}}, {4e-5, 3e-5, 0.0, 4e-5}},
        SourceCase{Model::f_kub2, {CoeffSource::paper_fit, {}}, {1e-6, 3e-6, 0.0, 2e-7}},
        SourceCase{Model::f_comb, {CoeffSource::paper_closed_form, {}}, {1e-6, 3e-6, 1e-4, 5e-7}},
        SourceCase{Model::f_comb, {CoeffSource::paper_fit, {}}, {1e-6, 3e-6, 5e-7, 2e-7}},
        SourceCase{Model::f_comb, {CoeffSource::paper_fit, ConnectSource::exact}, {1e-6, 3e-6, 7e-7, 2e-7}},
        SourceCase{Model::f_comb, {CoeffSource::exact, ConnectSource::paper_simplified}, {1e-6, 3e-6, 5e-7, 5e-7}}),
    [](const ::testing::TestParamInfo<SourceCase>& p) {
      std::string name = fcomb::brdf::file_name(p.param.model, p.param.source);
      return name.substr(6, name.size() - 11);  // fcomb_<...>.brdf
    });

}  // namespace
