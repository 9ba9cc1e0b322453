// `fcomb compare`: one scene rendered once per model (shared geometry, Vulkan session and renderer; one pipeline per
// model), each image written, error heatmaps and metrics against exact Blinn-Phong, and a labelled contact sheet.
// The comparison itself is render/compare; this parses the options, opens the session and writes the files.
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
#include "cli/compare.hpp"
#include "image/image_output.hpp"
#include "scene/input_error.hpp"
#include "cli/render_report.hpp"
#include "scene/scene_loader.hpp"

namespace fcomb::cli {
namespace {

struct CompareCliOptions {
  render::CommonCliOptions common;
  std::string out;
  std::vector<std::string> models{"blinn_phong", "f_kv", "f_kub", "f_comb"};
  double heatmap_scale = 0.0;
  CLI::Option* heatmap_scale_opt = nullptr;
};

int run(const CompareCliOptions& o) {
  const render::CommonCliOptions& c = o.common;
  const auto total_start = Clock::now();
  render::CompareOptions options;
  for (const std::string& name : o.models) {
    const auto m = render::parse_shading_model(name);
    if (!m) {
      throw render::InputError(fmt::format("--models: '{}' is not one of {}", name, render::shading_model_names()));
    }
    options.models.push_back(*m);
  }
  if (o.heatmap_scale_opt->count() > 0) {
    if (!(std::isfinite(o.heatmap_scale) && o.heatmap_scale > 0.0)) {
      throw render::InputError(fmt::format("--heatmap-scale must be > 0, not {}", o.heatmap_scale));
    }
    options.heatmap_scale = o.heatmap_scale;
  }
  options.frame = render::frame_options(c);
  options.display = render::display_transform(c);
  options.shading.source = render::coeff_source(c);
  options.width = c.width;
  options.height = c.height;
  options.scene_path = c.scene;

  // Progress lines start only once every input is known to be good: errors stay the one line the CLI promises.
  const render::Scene scene = render::load_scene(c.scene);
  for (const std::string& w : scene.warnings) std::fprintf(stderr, "fcomb compare: warning: %s\n", w.c_str());
  // Every file of the comparison appears together or not at all. The ones named up front are staged now, so an
  // unwritable folder or --json fails before the renders (and before any progress line).
  const std::filesystem::path dir = o.out;
  // Named by scene, so several scenes can share one output folder (the main job renders Teapot and Robot there).
  const std::string metrics_file = fmt::format("{}_metrics", scene.name);
  io::StagedOutputs outputs;
  outputs.protect_inputs(scene.input_files);
  outputs.stage(dir / (metrics_file + ".json"));
  if (!c.json_path.empty()) outputs.stage(c.json_path);
  options.shading.shininess = render::shininess_override(c);
  options.shading.normalize = c.normalize;
  options.shading.shading = shading_mode(c);
  apply_per_pixel_rule(c, options.shading);
  std::vector<render::CompareRun> runs = render::plan_comparison(scene, options);
  // The images, heatmaps, contact sheet and table too: a name that is one of the scene's files, a folder or a
  // device fails here, before the renders.
  for (const render::CompareRun& r : runs) {
    outputs.stage(dir / r.image_file);
    if (!r.heatmap_file.empty()) outputs.stage(dir / r.heatmap_file);
  }
  outputs.stage(dir / render::contact_sheet_file(scene));
  outputs.stage(dir / (metrics_file + ".md"));
  if (c.verbose) {
    for (const auto& r : runs) std::fputs(render::describe_plan(scene, r.plan).c_str(), stderr);
  }

  const RenderSession session = open_render_session(c);
  const vk::Device& device = session.device();
  const VkSampleCountFlagBits samples = session.samples;
  const std::size_t count = runs.size();
  render::CompareProgress progress;
  progress.rendering = [&] {
    std::fprintf(stderr, "fcomb compare: %s (%zu instances, %zu materials) on %s, %ux%u, %ux MSAA, %zu models\n",
                 c.scene.c_str(), scene.instances.size(), scene.materials.size(), device.info().name.c_str(), c.width,
                 c.height, static_cast<uint32_t>(samples), count);
  };
  progress.rendered = [&](std::size_t i, const render::CompareRun& r) {
    std::fprintf(stderr, "fcomb compare: [%zu/%zu] %s (%s): %.1f ms (pipeline %.1f ms)\n", i + 1, count,
                 r.model.name.c_str(), render::n_label(r.plan).c_str(), r.timings.submit_ms, r.timings.pipelines_ms);
  };
  const render::CompareReport report =
      render::run_comparison(device, samples, scene, std::move(runs), options, progress);
  if (report.non_finite) {
    std::fprintf(stderr, "fcomb: error: %s rendered %zu non-finite values; nothing written\n",
                 report.non_finite->model.c_str(), report.non_finite->values);
    return kExitCheckFailed;
  }

  for (const render::CompareRun& r : report.runs) {
    outputs.write(dir / r.image_file, render::encode_image(render::ImageFormat::png, r.display.image));
    if (r.heatmap) outputs.write(dir / r.heatmap_file, render::encode_png(*r.heatmap));
  }
  outputs.write(dir / report.contact_sheet_file, render::encode_png(report.contact_sheet));
  const std::string table = render::compare_table(report);
  std::fputs(table.c_str(), stdout);
  const std::size_t messages = session.vulkan.validation_messages();
  nlohmann::json j = render::to_json(report);
  j["validation"] = c.validation;
  j["validation_messages"] = messages;
  j["total_ms"] = ms_since(total_start);
  outputs.write(dir / (metrics_file + ".json"), j.dump(2) + "\n");
  outputs.write(dir / (metrics_file + ".md"), table);
  if (!c.json_path.empty()) outputs.write(c.json_path, j.dump(2) + "\n");
  outputs.commit();
  std::fprintf(stderr, "fcomb compare: wrote %zu images, %zu heatmaps, %s and %s.json to %s (%.0f ms)\n",
               report.runs.size(), report.runs.size() - 1, report.contact_sheet_file.c_str(), metrics_file.c_str(),
               dir.string().c_str(), ms_since(total_start));
  if (messages > 0) {
    std::fprintf(stderr, "fcomb: error: %zu Vulkan validation messages\n", messages);
    return kExitCheckFailed;
  }
  return kExitOk;
}

}  // namespace

Command add_compare_command(CLI::App& app) {
  auto o = std::make_shared<CompareCliOptions>();
  CLI::App* sub = app.add_subcommand(
      "compare", "render a glTF scene once per model; images, heatmaps and metrics against exact blinn_phong");
  render::add_common_options(*sub, o->common);
  sub->add_option("--out", o->out, "output folder")->required();
  sub->add_option("--models", o->models,
                  "comma-separated models (default blinn_phong,f_kv,f_kub,f_comb; blinn_phong is always rendered "
                  "as the reference)")
      ->delimiter(',');
  o->heatmap_scale_opt = sub->add_option("--heatmap-scale", o->heatmap_scale,
                                         "difference shown at the top of the heatmap ramp (default: the largest "
                                         "max abs difference of all models)");
  return [o] { return run(*o); };
}

}  // namespace fcomb::cli
