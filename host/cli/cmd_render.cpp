// `fcomb render`: one glTF scene, one image (PNG 8-bit sRGB or EXR float linear), shaded with one fcomb specular
// model per material through a Vulkan graphics pipeline specialised for that model.
#include <cmath>
#include <cstdio>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "io/output_files.hpp"
#include "cli/render_setup.hpp"
#include "cli/render_options.hpp"
#include "image/image_output.hpp"
#include "scene/input_error.hpp"
#include "cli/render_report.hpp"
#include "render/renderer.hpp"
#include "scene/scene_loader.hpp"
#include "shading/shading_plan.hpp"

namespace fcomb::cli {
namespace {

struct RenderCliOptions {
  render::CommonCliOptions common;
  std::string out;
  std::string model = "f_comb";
  CLI::Option* model_opt = nullptr;
  double max_error = 0.0;
  CLI::Option* max_error_opt = nullptr;
  std::string costs;
};

int run(const RenderCliOptions& o) {
  const render::CommonCliOptions& c = o.common;
  const auto total_start = Clock::now();
  render::image_format_for(o.out);  // a bad extension fails before any work
  const auto model = render::parse_shading_model(o.model);
  if (!model) {
    throw render::InputError(
        fmt::format("--model must be one of {}, not '{}'", render::shading_model_names(), o.model));
  }
  const render::FrameOptions frame_options = render::frame_options(c);
  const render::DisplayTransform display_transform = render::display_transform(c);
  // The image and the --json appear together or not at all; staged now, an unwritable one fails before the work.
  io::StagedOutputs outputs;
  outputs.protect_input(c.scene);
  if (!o.costs.empty()) outputs.protect_input(o.costs);  // read after the render's set-up: no output may be it
  outputs.stage(o.out);
  if (!c.json_path.empty()) outputs.stage(c.json_path);

  auto t = Clock::now();
  const render::Scene scene = render::load_scene(c.scene);
  outputs.protect_inputs(scene.input_files);
  const double load_ms = ms_since(t);
  for (const std::string& w : scene.warnings) std::fprintf(stderr, "fcomb render: warning: %s\n", w.c_str());

  render::ShadingOptions shading;
  shading.default_model = *model;
  shading.force_model = o.model_opt->count() > 0;
  shading.source = render::coeff_source(c);
  shading.shininess = render::shininess_override(c);
  shading.normalize = c.normalize;
  shading.shading = shading_mode(c);
  render::apply_per_pixel_rule(c, shading);
  if (o.max_error_opt->count() > 0) {
    if (o.model_opt->count() > 0) throw render::InputError("--model and --max-error exclude each other");
    if (!(o.max_error > 0.0) || !std::isfinite(o.max_error)) {
      throw render::InputError(fmt::format("--max-error must be a positive number, not {}", o.max_error));
    }
    shading.max_error = o.max_error;
    if (!o.costs.empty()) shading.costs = model_costs_from_bench(o.costs);
  } else if (!o.costs.empty()) {
    throw render::InputError("--costs needs --max-error");
  }
  t = Clock::now();
  const render::ShadingPlan plan = render::plan_shading(scene, shading);
  const double coefficients_ms = ms_since(t);
  if (c.verbose) std::fputs(render::describe_plan(scene, plan).c_str(), stderr);
  for (const std::string& w : plan.warnings) std::fprintf(stderr, "fcomb render: warning: %s\n", w.c_str());

  t = Clock::now();
  const RenderSession session = open_render_session(c);
  const vk::Device& device = session.device();
  const VkSampleCountFlagBits samples = session.samples;
  const double session_ms = ms_since(t);
  if (c.verbose)
    std::fprintf(stderr, "device: %s, %ux%u, %ux MSAA\n", device.info().name.c_str(), c.width, c.height,
                 static_cast<uint32_t>(samples));

  const render::PreparedFrame frame = render::prepare_frame(scene, frame_options);
  t = Clock::now();
  render::Renderer renderer(device, scene, c.width, c.height, samples);
  const double upload_ms = ms_since(t);
  const render::RenderOutput result = renderer.render(frame.settings, plan);
  device.wait_idle();

  if (const std::size_t bad = result.image.non_finite_count(); bad > 0) {
    std::fprintf(stderr, "fcomb: error: the render has %zu non-finite values; %s not written\n", bad, o.out.c_str());
    return kExitCheckFailed;
  }
  t = Clock::now();
  // PNG: exposure and tone map, then the shared sRGB encoding. EXR: the linear radiance the metrics see, untouched
  // (an EXR viewer has its own exposure; a tone-mapped EXR would no longer be radiance).
  const render::ImageFormat format = render::image_format_for(o.out);
  const render::DisplayImage display = render::apply_display_transform(result.image, display_transform);
  outputs.write(o.out, render::encode_image(format, format == render::ImageFormat::png ? display.image : result.image));
  const double write_ms = ms_since(t);
  const std::size_t messages = session.vulkan.validation_messages();

  if (!c.json_path.empty()) {
    nlohmann::json j;
    j["scene"] = render::scene_json(scene);
    j["scene"]["path"] = c.scene;
    j["output"] = o.out;
    j["device"] = render::device_json(device);
    j["frame"] = render::frame_json(frame, c.width, c.height, samples);
    j["display"] = render::display_json(display_transform, display);
    j["display"]["applied_to_output"] = format == render::ImageFormat::png;
    j["source"] = c.source;
    j["normalize"] = c.normalize;
    j["shading"] = render::plan_json(scene, plan);
    j["timings_ms"] = {
        {"load", load_ms},
        {"coefficients", coefficients_ms},
        {"vulkan_setup", session_ms},
        {"upload", upload_ms},
        {"pipelines", result.timings.pipelines_ms},
        {"render_gpu", result.timings.gpu_ms < 0 ? nlohmann::json(nullptr) : nlohmann::json(result.timings.gpu_ms)},
        {"render_submit_readback", result.timings.submit_ms},
        {"write", write_ms},
        {"total", ms_since(total_start)}};
    j["validation"] = c.validation;
    j["validation_messages"] = messages;
    outputs.write(c.json_path, j.dump(2) + "\n");
  }
  outputs.commit();
  std::fprintf(stderr, "fcomb render: %s -> %s (%ux%u, %ux MSAA, %zu pipeline%s, %.1f ms render)\n", c.scene.c_str(),
               o.out.c_str(), c.width, c.height, static_cast<uint32_t>(samples), plan.pipelines.size(),
               plan.pipelines.size() == 1 ? "" : "s", result.timings.submit_ms);
  if (messages > 0) {
    std::fprintf(stderr, "fcomb: error: %zu Vulkan validation messages\n", messages);
    return kExitCheckFailed;
  }
  return kExitOk;
}

}  // namespace

Command add_render_command(CLI::App& app) {
  auto o = std::make_shared<RenderCliOptions>();
  CLI::App* sub = app.add_subcommand("render", "render a glTF scene offscreen with one fcomb specular model");
  render::add_common_options(*sub, o->common);
  sub->add_option("--out", o->out, "output image: .png (8-bit sRGB) or .exr (float linear)")->required();
  o->model_opt = sub->add_option("--model", o->model,
                                 "specular model for every material (default f_comb, or extras.fcomb.model per "
                                 "material): " +
                                     render::shading_model_names());
  o->max_error_opt = sub->add_option("--max-error", o->max_error,
                                     "per material, the cheapest model whose max abs error at its n is within this "
                                     "budget (e.g. 0.01); excludes --model");
  sub->add_option("--costs", o->costs, "model costs from a `fcomb bench --json` file (default: lavapipe's)");
  return [o] { return run(*o); };
}

}  // namespace fcomb::cli
