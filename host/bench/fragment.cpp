#include "bench/fragment.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "bench/kernels.hpp"
#include "render/frame_setup.hpp"
#include "render/renderer.hpp"
#include "render/render_targets.hpp"
#include "render/scene_loader.hpp"
#include "render/shading_model.hpp"
#include "render/shading_plan.hpp"

namespace fcomb::bench {
namespace {

render::ShadingPlan without_lobe(render::ShadingPlan plan) {
  for (auto& s : plan.sets) s.model.glsl_id = kEmptyKernelId;
  for (auto& m : plan.pipelines) m.glsl_id = kEmptyKernelId;
  for (auto& v : plan.variants) v.model.glsl_id = kEmptyKernelId;
  return plan;
}

}  // namespace

bool fragment_available() { return true; }

std::vector<FragmentResult> measure_fragment(const vk::Device& device, const FragmentScene& fs,
                                             const FragmentOptions& o) {
  const auto pow_it = std::find(o.models.begin(), o.models.end(), "blinn_phong");
  if (pow_it == o.models.end()) throw std::invalid_argument("fragment bench: the models must include blinn_phong");
  const std::size_t pow_i = static_cast<std::size_t>(pow_it - o.models.begin());
  const render::Scene scene = render::load_scene(fs.path);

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
  const render::PreparedFrame frame = render::prepare_frame(scene, frame_options);
  const render::TargetFormats formats = render::choose_formats(device);
  render::check_image_size(device, o.width, o.height);
  // One sample: MSAA would multiply the shading by the coverage, not measure it.
  render::Renderer renderer(device, scene, o.width, o.height, render::choose_samples(device, formats, 1u));

  std::vector<render::ShadingPlan> plans;
  for (const auto& name : o.models) {
    const auto model = render::parse_shading_model(name);
    if (!model) throw std::invalid_argument("fragment bench: unknown model " + name);
    render::ShadingOptions so;
    so.default_model = *model;
    so.force_model = true;
    so.fallback_to_exact = true;
    so.shininess = o.shininess;
    plans.push_back(render::plan_shading(scene, so));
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

}  // namespace fcomb::bench
