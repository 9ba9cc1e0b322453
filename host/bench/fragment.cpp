#include "bench/fragment.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "bench/kernels.hpp"
#include "render/frame_setup.hpp"
#include "gpu/gpu_layout.hpp"
#include "render/renderer.hpp"
#include "render/render_targets.hpp"
#include "scene/scene_loader.hpp"
#include "shading/shading_model.hpp"
#include "shading/shading_plan.hpp"

namespace fcomb::bench {
namespace {

render::ShadingPlan with_model_id(render::ShadingPlan plan, int id) {
  for (auto& s : plan.sets) s.model.glsl_id = id;
  for (auto& m : plan.pipelines) m.glsl_id = id;
  for (auto& v : plan.variants) v.model.glsl_id = id;
  return plan;
}

render::ShadingPlan without_lobe(render::ShadingPlan plan) { return with_model_id(std::move(plan), kEmptyKernelId); }

// The scene, its frame and what the fragment benches share: the full-screen scene's camera inside the sphere.
struct FragmentSetup {
  render::Scene scene;
  render::PreparedFrame frame;
};

FragmentSetup setup(const vk::Device& device, const FragmentScene& fs, const FragmentOptions& o) {
  FragmentSetup s{render::load_scene(fs.path), {}};
  render::FrameOptions frame_options;
  frame_options.width = o.width;
  frame_options.height = o.height;
  if (fs.fill_frame) {
    // assets/sphere.gltf has radius 0.5 at the origin: from 0.6 away its silhouette spans +-56 degrees, so a
    // 60-degree view sees sphere everywhere, lit from the camera: a G-buffer-like full-screen shading pass.
    frame_options.camera.eye = glm::dvec3(0.0, 0.0, 0.6);
    frame_options.camera.target = glm::dvec3(0.0, 0.0, 0.0);
    frame_options.camera.yfov_degrees = 60.0;
    frame_options.light.direction = glm::dvec3(0.2, 0.3, 1.0);
  }
  s.frame = render::prepare_frame(s.scene, frame_options);
  render::check_image_size(device, o.width, o.height);
  return s;
}

render::ShadingPlan plan_for(const render::Scene& scene, const std::string& name, double shininess) {
  const auto model = render::parse_shading_model(name);
  if (!model) throw std::invalid_argument("fragment bench: unknown model " + name);
  render::ShadingOptions so;
  so.default_model = *model;
  so.force_model = true;
  so.fallback_to_exact = true;
  so.shininess = shininess;
  return render::plan_shading(scene, so);
}

}  // namespace

bool fragment_available() { return true; }

std::vector<FragmentResult> measure_fragment(const vk::Device& device, const FragmentScene& fs,
                                             const FragmentOptions& o) {
  const auto pow_it = std::find(o.models.begin(), o.models.end(), "blinn_phong");
  if (pow_it == o.models.end()) throw std::invalid_argument("fragment bench: the models must include blinn_phong");
  const std::size_t pow_i = static_cast<std::size_t>(pow_it - o.models.begin());
  const FragmentSetup fsu = setup(device, fs, o);
  const render::Scene& scene = fsu.scene;
  const render::PreparedFrame& frame = fsu.frame;
  const render::TargetFormats formats = render::choose_formats(device);
  // One sample: MSAA would multiply the shading by the coverage, not measure it.
  render::Renderer renderer(device, scene, o.width, o.height, render::choose_samples(device, formats, 1u));

  std::vector<render::ShadingPlan> plans;
  for (const auto& name : o.models) {
    plans.push_back(plan_for(scene, name, o.shininess));
    renderer.render(frame.settings, plans.back());  // builds the pipeline outside the timed loop
  }
  std::vector<std::string> names = o.models;
  names.push_back(kNoSpecular);
  plans.push_back(without_lobe(plans[pow_i]));
  renderer.render(frame.settings, plans.back());
  const std::size_t floor_i = plans.size() - 1;
  std::vector<std::vector<double>> ms(plans.size());
  for (uint32_t rep = 0; rep < o.warmup + o.repetitions; ++rep) {
    if (o.progress)
      o.progress(
          fmt::format("{} {}x{}, repetition {}/{}", fs.name, o.width, o.height, rep + 1, o.warmup + o.repetitions));
    for (std::size_t k = 0; k < plans.size(); ++k) {
      const std::size_t m = (k + rep) % plans.size();  // rotate the order
      const double gpu = renderer.render(frame.settings, plans[m]).timings.gpu_ms;
      if (gpu < 0) throw std::invalid_argument("fragment bench: the device has no timestamps on its queue");
      if (rep >= o.warmup) ms[m].push_back(gpu);
    }
  }
  std::vector<FragmentResult> out;
  for (std::size_t m = 0; m < plans.size(); ++m) {
    std::vector<double> ratio, net;
    for (std::size_t r = 0; r < ms[m].size(); ++r) {
      ratio.push_back(ms[m][r] / ms[pow_i][r]);
      net.push_back((ms[m][r] - ms[floor_i][r]) / (ms[pow_i][r] - ms[floor_i][r]));
    }
    out.push_back({fs.name, names[m], o.width, o.height, summarize(ms[m]), summarize(ratio), summarize(net)});
  }
  return out;
}

std::vector<FragmentPart> measure_fragment_breakdown(const vk::Device& device, const FragmentScene& fs,
                                                     const FragmentOptions& o) {
  const FragmentSetup fsu = setup(device, fs, o);
  const render::TargetFormats formats = render::choose_formats(device);
  const render::ShadingPlan pow = plan_for(fsu.scene, "blinn_phong", o.shininess);
  // The pass begins, clears and ends with no draws: the same scene without its instances.
  render::Scene no_draws = fsu.scene;
  no_draws.instances.clear();
  const render::ShadingPlan clear = plan_for(no_draws, "blinn_phong", o.shininess);
  struct Pass {
    std::string part;
    render::Renderer* renderer;
    render::ShadingPlan plan;
  };
  render::Renderer single(device, fsu.scene, o.width, o.height, VK_SAMPLE_COUNT_1_BIT);
  render::Renderer empty(device, no_draws, o.width, o.height, VK_SAMPLE_COUNT_1_BIT);
  std::optional<render::Renderer> half, msaa;
  std::vector<Pass> passes = {{"clear", &empty, clear},
                              {"flat", &single, with_model_id(pow, render::gpu_layout::kFlatFragmentId)},
                              {kNoSpecular, &single, without_lobe(pow)},
                              {"pow", &single, pow}};
  if (formats.color != VK_FORMAT_R16G16B16A16_SFLOAT &&
      vk::supports_optimal_features(device, VK_FORMAT_R16G16B16A16_SFLOAT,
                                    VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT)) {
    half.emplace(device, fsu.scene, o.width, o.height, VK_SAMPLE_COUNT_1_BIT, VK_FORMAT_R16G16B16A16_SFLOAT);
    passes.push_back({"pow_rgba16f", &*half, pow});
  }
  if (render::usable_sample_counts(device, formats) & VK_SAMPLE_COUNT_4_BIT) {
    msaa.emplace(device, fsu.scene, o.width, o.height, VK_SAMPLE_COUNT_4_BIT);
    passes.push_back({"pow_msaa4", &*msaa, pow});
  }
  for (const Pass& p : passes) p.renderer->render(fsu.frame.settings, p.plan);  // pipelines outside the loop
  const std::size_t pow_i = 3;
  std::vector<std::vector<double>> ms(passes.size() + 2);  // + readback_copy, host_read (of the pow pass)
  for (uint32_t rep = 0; rep < o.warmup + o.repetitions; ++rep) {
    if (o.progress) {
      o.progress(fmt::format("{} breakdown {}x{}, repetition {}/{}", fs.name, o.width, o.height, rep + 1,
                             o.warmup + o.repetitions));
    }
    for (std::size_t k = 0; k < passes.size(); ++k) {
      const std::size_t m = (k + rep) % passes.size();
      const render::RenderTimings t = passes[m].renderer->render(fsu.frame.settings, passes[m].plan).timings;
      if (t.gpu_ms < 0) throw std::invalid_argument("fragment bench: the device has no timestamps on its queue");
      if (rep < o.warmup) continue;
      ms[m].push_back(t.gpu_ms);
      if (m == pow_i) {
        ms[passes.size()].push_back(t.readback_gpu_ms);
        ms[passes.size() + 1].push_back(t.read_ms);
      }
    }
  }
  std::vector<FragmentPart> out;
  for (std::size_t m = 0; m < ms.size(); ++m) {
    std::vector<double> ratio;
    for (std::size_t r = 0; r < ms[m].size(); ++r) ratio.push_back(ms[m][r] / ms[pow_i][r]);
    const std::string part = m < passes.size() ? passes[m].part : m == passes.size() ? "readback_copy" : "host_read";
    out.push_back({fs.name, part, o.width, o.height, summarize(ms[m]), summarize(ratio)});
  }
  return out;
}

}  // namespace fcomb::bench
