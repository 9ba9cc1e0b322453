// `fcomb view`: the live viewer. A GLFW window showing what `fcomb render` would write for the same options (same
// renderer, same sRGB encoding), with an orbit camera, keys to switch the model and n, and the model, n and frame
// time on screen. Headless runs (tests, CI) go through Xvfb: --frames and --screenshot make it finite and checkable.
#include <cstdio>
#include <memory>
#include <string>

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
#include "scene/scene_loader.hpp"
#include "shading/shading_plan.hpp"
#include "image/text.hpp"
#include "view/overlay.hpp"
#include "view/viewer.hpp"
#include "view/window.hpp"

namespace fcomb::cli {
namespace {

constexpr const char* kKeyHelp =
    "Keys and mouse:\n"
    "  left drag         orbit the camera around the scene (world +Y stays up)\n"
    "  wheel             zoom (10 % per step)\n"
    "  Left / Right      previous / next specular model (every model `fcomb render --model` takes)\n"
    "  1 .. 9            the first nine models in that order (keypad digits too)\n"
    "  Up / Down         n (shininess, every material) times / divided by 1.25, within [1, 10000]\n"
    "  R                 reset camera, model and n to the command line's\n"
    "  Esc / Q           quit\n"
    "The first frame shows exactly what `fcomb render` writes for the same scene, options and size.";

struct ViewCliOptions {
  render::CommonCliOptions common;
  std::string model = "f_comb";
  CLI::Option* model_opt = nullptr;
  uint64_t frames = 0;
  std::string screenshot;
  bool no_overlay = false;
};

int run(const ViewCliOptions& o) {
  const render::CommonCliOptions& c = o.common;
  if (!o.screenshot.empty() && render::image_format_for(o.screenshot) != render::ImageFormat::png) {
    throw render::InputError("--screenshot writes 8-bit sRGB, name a .png file");
  }
  const auto model = render::parse_shading_model(o.model);
  if (!model) {
    throw render::InputError(
        fmt::format("--model must be one of {}, not '{}'", render::shading_model_names(), o.model));
  }
  view::ViewerOptions vo;
  vo.frame = render::frame_options(c);
  vo.display = render::display_transform(c);
  vo.shading.default_model = *model;
  vo.shading.force_model = o.model_opt->count() > 0;
  vo.shading.source = render::coeff_source(c);
  vo.shading.shininess = render::shininess_override(c);
  vo.shading.normalize = c.normalize;
  vo.shading.shading = shading_mode(c);
  apply_per_pixel_rule(c, vo.shading);
  vo.frames = o.frames;
  vo.overlay = !o.no_overlay;
  vo.read_back = !o.screenshot.empty();
  vo.verbose = c.verbose;

  const render::Scene scene = render::load_scene(c.scene);
  for (const std::string& w : scene.warnings) std::fprintf(stderr, "fcomb view: warning: %s\n", w.c_str());
  vo.scene_label = scene.name;
  (void)render::plan_shading(scene, vo.shading);  // bad n / source fail before a window opens
  (void)render::prepare_frame(scene, vo.frame);   // bad camera / light / ambient too
  if (vo.overlay) (void)render::label_font();     // and a missing overlay font

  // The screenshot and the --json appear together or not at all; staged now, an unwritable one fails first.
  io::StagedOutputs outputs;
  outputs.protect_inputs(scene.input_files);
  if (!o.screenshot.empty()) outputs.stage(o.screenshot);
  if (!c.json_path.empty()) outputs.stage(c.json_path);

  // Window system first: no display is the likeliest failure and needs no Vulkan to report.
  view::Glfw glfw;
  SessionExtensions extensions;
  extensions.instance = view::Glfw::required_instance_extensions();
  extensions.device = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
  const RenderSession session = open_render_session(c, extensions);
  const vk::Device& device = session.device();
  vo.samples = session.samples;

  view::Window window(c.width, c.height, "fcomb view - " + scene.name);  // the full title comes with frame 1
  const vk::Surface surface = window.create_surface(*session.vulkan.instance);
  const view::ViewerResult result = view::run_viewer(window, device, surface, scene, vo);

  if (!o.screenshot.empty()) {
    if (!result.last_presented) throw render::InputError("--screenshot: no frame was presented");
    outputs.write(o.screenshot, render::encode_png(*result.last_presented));
  }
  const std::size_t messages = session.vulkan.validation_messages();
  if (!c.json_path.empty()) {
    nlohmann::json j;
    j["scene"] = c.scene;
    j["device"] = device.info().name;
    j["frames"] = result.frames;
    j["extent"] = {result.extent.width, result.extent.height};
    j["swapchain_format"] = static_cast<int>(result.format);
    j["samples"] = static_cast<uint32_t>(vo.samples);
    j["model"] = result.model;
    j["shininess"] = result.shininess;
    j["display"] = render::display_json(vo.display);
    j["timings_ms"] = {{"first_frame", result.first_frame_ms},
                       {"mean_frame", result.mean_frame_ms},
                       {"mean_render_submit_readback", result.mean_render_ms}};
    j["screenshot"] = o.screenshot;
    j["validation"] = c.validation;
    j["validation_messages"] = messages;
    outputs.write(c.json_path, j.dump(2) + "\n");
  }
  outputs.commit();
  std::fprintf(stderr,
               "fcomb view: %s: %llu frame%s at %ux%u (%ux MSAA, swapchain format %d), first %.1f ms, then %.1f ms "
               "mean (render %.1f ms); last: %s, %s\n",
               c.scene.c_str(), static_cast<unsigned long long>(result.frames), result.frames == 1 ? "" : "s",
               result.extent.width, result.extent.height, static_cast<uint32_t>(vo.samples),
               static_cast<int>(result.format), result.first_frame_ms, result.mean_frame_ms, result.mean_render_ms,
               result.model.c_str(), result.shininess.c_str());
  if (messages > 0) {
    std::fprintf(stderr, "fcomb: error: %zu Vulkan validation messages\n", messages);
    return kExitCheckFailed;
  }
  return kExitOk;
}

}  // namespace

Command add_view_command(CLI::App& app) {
  auto o = std::make_shared<ViewCliOptions>();
  CLI::App* sub = app.add_subcommand("view", "show a glTF scene in a window: orbit camera, switch model and n live");
  render::add_common_options(*sub, o->common);
  o->model_opt = sub->add_option("--model", o->model,
                                 "specular model at start for every material (default f_comb, or extras.fcomb.model "
                                 "per material): " +
                                     render::shading_model_names());
  sub->add_option("--frames", o->frames,
                  "quit after this many presented frames, drawn back to back (default: run "
                  "until closed, drawing only on input)");
  sub->add_option("--screenshot", o->screenshot,
                  "at exit, write the last presented image, read back from the swapchain, as PNG");
  sub->add_flag("--no-overlay", o->no_overlay, "no text on screen (model, n, frame time)");
  sub->footer(kKeyHelp);
  return [o] { return run(*o); };
}

}  // namespace fcomb::cli
