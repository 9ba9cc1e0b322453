// `fcomb compare`: one scene rendered once per model (shared geometry, Vulkan session and renderer; one pipeline per
// model), each image written, error heatmaps and metrics against exact Blinn-Phong, and a labelled contact sheet.
#include <algorithm>
#include <cstdio>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/output_files.hpp"
#include "cli/render_setup.hpp"
#include "render/cli_options.hpp"
#include "render/contact_sheet.hpp"
#include "render/heatmap.hpp"
#include "render/image_metrics.hpp"
#include "render/image_output.hpp"
#include "render/input_error.hpp"
#include "render/render_report.hpp"
#include "render/renderer.hpp"
#include "render/scene_loader.hpp"
#include "render/shading_plan.hpp"

namespace fcomb::cli {
namespace {

constexpr const char* kReference = "blinn_phong";

struct CompareCliOptions {
  render::CommonCliOptions common;
  std::string out;
  std::vector<std::string> models{"blinn_phong", "f_kv", "f_kub", "f_comb"};
  double heatmap_scale = 0.0;
  CLI::Option* heatmap_scale_opt = nullptr;
};

struct ModelRun {
  render::ShadingModel model;
  render::ShadingPlan plan;
  render::FloatImage image;
  render::RenderTimings timings;
  render::ImageMetrics metrics;
  std::string image_file;
  std::string heatmap_file;
};

// "n=80" or "n=5,36,80,256": the distinct exponents this model was solved for.
std::string n_label(const render::ShadingPlan& plan) {
  std::vector<double> ns;
  for (const auto& s : plan.sets) ns.push_back(s.n);
  std::sort(ns.begin(), ns.end());
  ns.erase(std::unique(ns.begin(), ns.end()), ns.end());
  std::string out = "n=";
  for (std::size_t i = 0; i < ns.size(); ++i) out += (i ? "," : "") + render::short_number(ns[i]);
  return out;
}

std::string psnr_text(const std::optional<double>& p) { return p ? fmt::format("{:.2f}", *p) : "inf"; }

int run(const CompareCliOptions& o) {
  const render::CommonCliOptions& c = o.common;
  const auto total_start = Clock::now();
  std::vector<render::ShadingModel> models;
  for (const std::string& name : o.models) {
    const auto m = render::parse_shading_model(name);
    if (!m) {
      throw render::InputError(fmt::format("--models: '{}' is not one of {}", name, render::shading_model_names()));
    }
    if (std::find(models.begin(), models.end(), *m) == models.end()) models.push_back(*m);
  }
  // The metrics are against exact Blinn-Phong: render it first even when not asked for.
  const render::ShadingModel reference = *render::parse_shading_model(kReference);
  models.erase(std::remove(models.begin(), models.end(), reference), models.end());
  models.insert(models.begin(), reference);
  if (o.heatmap_scale_opt->count() > 0 && !(std::isfinite(o.heatmap_scale) && o.heatmap_scale > 0.0)) {
    throw render::InputError(fmt::format("--heatmap-scale must be > 0, not {}", o.heatmap_scale));
  }
  const render::FrameOptions frame_options = render::frame_options(c);
  const CoeffSource source = render::coeff_source(c);

  // Progress lines start only once every input is known to be good: errors stay the one line the CLI promises.
  const render::Scene scene = render::load_scene(c.scene);
  for (const std::string& w : scene.warnings) std::fprintf(stderr, "fcomb compare: warning: %s\n", w.c_str());
  // Every file of the comparison appears together or not at all. The ones named up front are staged now, so an
  // unwritable folder or --json fails before the renders (and before any progress line).
  const std::filesystem::path dir = o.out;
  // Named by scene, so several scenes can share one output folder (the main job renders Teapot and Robot there).
  const std::string metrics_file = fmt::format("{}_metrics", scene.name);
  StagedOutputs outputs;
  outputs.stage(dir / (metrics_file + ".json"));
  if (!c.json_path.empty()) outputs.stage(c.json_path);
  std::vector<ModelRun> runs;
  for (const auto& m : models) {
    render::ShadingOptions shading;
    shading.default_model = m;
    shading.force_model = true;
    shading.source = source;
    shading.fallback_to_exact = true;  // f_kub has no paper_fit: compare it with its exact coefficients
    shading.shininess = render::shininess_override(c);
    shading.normalize = c.normalize;
    runs.push_back({m, render::plan_shading(scene, shading), {}, {}, {}, {}, {}});
    if (c.verbose) std::fputs(render::describe_plan(scene, runs.back().plan).c_str(), stderr);
  }

  const RenderSession session = open_render_session(c);
  const vk::Device& device = session.device();
  const VkSampleCountFlagBits samples = session.samples;
  const render::PreparedFrame frame = render::prepare_frame(scene, frame_options);
  render::Renderer renderer(device, scene, c.width, c.height, samples);
  std::fprintf(stderr, "fcomb compare: %s (%zu instances, %zu materials) on %s, %ux%u, %ux MSAA, %zu models\n",
               c.scene.c_str(), scene.instances.size(), scene.materials.size(), device.info().name.c_str(), c.width,
               c.height, static_cast<uint32_t>(samples), runs.size());

  for (std::size_t i = 0; i < runs.size(); ++i) {
    ModelRun& r = runs[i];
    render::RenderOutput out = renderer.render(frame.settings, r.plan);
    r.image = std::move(out.image);
    r.timings = out.timings;
    std::fprintf(stderr, "fcomb compare: [%zu/%zu] %s (%s): %.1f ms (pipeline %.1f ms)\n", i + 1, runs.size(),
                 r.model.name.c_str(), n_label(r.plan).c_str(), r.timings.submit_ms, r.timings.pipelines_ms);
    if (const std::size_t bad = r.image.non_finite_count(); bad > 0) {
      std::fprintf(stderr, "fcomb: error: %s rendered %zu non-finite values; nothing written\n", r.model.name.c_str(),
                   bad);
      return kExitCheckFailed;
    }
  }
  device.wait_idle();

  const render::FloatImage& ref = runs.front().image;
  double scale = 0.0;
  for (ModelRun& r : runs) {
    r.metrics = render::compare_images(r.image, ref);
    scale = std::max(scale, r.metrics.max_abs);
  }
  if (o.heatmap_scale_opt->count() > 0) scale = o.heatmap_scale;
  if (scale <= 0.0) scale = 1.0 / 255.0;  // every model equals the reference: any positive scale shows black

  std::vector<render::SheetColumn> columns;
  for (ModelRun& r : runs) {
    r.image_file = fmt::format("{}_{}.png", scene.name, r.model.name);
    render::write_image_to(outputs.stage(dir / r.image_file), render::ImageFormat::png, r.image);
    render::SheetColumn col{fmt::format("{} {}", r.model.name, n_label(r.plan)), r.image, std::nullopt, ""};
    if (!(r.model == reference)) {
      const auto diff = render::max_channel_difference(r.image, ref);
      render::Rgb8Image heat = render::heatmap(diff, r.image.width, r.image.height, scale,
                                               "|" + r.model.name + " - blinn_phong| max channel");
      r.heatmap_file = fmt::format("{}_{}_diff.png", scene.name, r.model.name);
      render::write_png_to(outputs.stage(dir / r.heatmap_file), heat);
      col.heatmap = std::move(heat);
      col.heatmap_label = fmt::format("max {} psnr {}", render::short_number(r.metrics.max_abs),
                                      psnr_text(r.metrics.psnr_db));
    }
    columns.push_back(std::move(col));
  }
  const std::string sheet_file = fmt::format("{}_contact_sheet.png", scene.name);
  render::write_png_to(outputs.stage(dir / sheet_file),
                    render::contact_sheet(columns, fmt::format("{}: specular models vs exact blinn_phong, heatmap "
                                                               "scale 0..{}",
                                                               scene.name, render::short_number(scale))));

  std::string table = "| model | n | source | max abs | mean abs | RMSE | PSNR (dB) | pixels > 1/255 |\n"
                      "|---|---|---|---|---|---|---|---|\n";
  nlohmann::json jm = nlohmann::json::array();
  for (const ModelRun& r : runs) {
    const auto& m = r.metrics;
    const std::string src = std::string(to_string(r.plan.sets.front().source));
    table += fmt::format("| {} | {} | {} | {:.4g} | {:.4g} | {:.4g} | {} | {:.2f} % |\n", r.model.name,
                         n_label(r.plan).substr(2), src, m.max_abs, m.mean_abs, m.rmse, psnr_text(m.psnr_db),
                         100.0 * m.pixels_over_1_255);
    std::vector<double> ns;
    for (const auto& s : r.plan.sets) ns.push_back(s.n);
    jm.push_back({{"model", r.model.name},
                  {"n", ns},
                  {"source", src},
                  {"image", r.image_file},
                  {"heatmap", r.heatmap_file.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.heatmap_file)},
                  {"max_abs", m.max_abs},
                  {"mean_abs", m.mean_abs},
                  {"rmse", m.rmse},
                  {"psnr_db", m.psnr_db ? nlohmann::json(*m.psnr_db) : nlohmann::json(nullptr)},
                  {"pixels_over_1_255", m.pixels_over_1_255},
                  {"render_ms", r.timings.submit_ms},
                  {"render_gpu_ms", r.timings.gpu_ms < 0 ? nlohmann::json(nullptr) : nlohmann::json(r.timings.gpu_ms)},
                  {"pipeline_ms", r.timings.pipelines_ms}});
  }
  std::fputs(table.c_str(), stdout);
  const std::size_t messages = session.vulkan.validation_messages();
  nlohmann::json j;
  j["scene"] = render::scene_json(scene);
  j["scene"]["path"] = c.scene;
  j["reference"] = kReference;
  j["definitions"] = {
      {"values", "linear-light RGB clamped to [0, 1], every pixel, three channels, before sRGB encoding"},
      {"max_abs", "max |model - blinn_phong|"},
      {"mean_abs", "mean |model - blinn_phong|"},
      {"rmse", "sqrt(mean (model - blinn_phong)^2)"},
      {"psnr_db", "10 log10(1 / MSE), peak 1; null = infinite (identical images)"},
      {"pixels_over_1_255", "fraction of pixels whose largest channel difference exceeds 1/255"},
      {"heatmap", "per pixel max over RGB of |difference|, inferno ramp from 0 to heatmap_scale (saturating)"}};
  j["heatmap_scale"] = scale;
  j["contact_sheet"] = sheet_file;
  j["device"] = render::device_json(device);
  j["frame"] = render::frame_json(frame, c.width, c.height, samples);
  j["models"] = jm;
  j["pipelines"] = nlohmann::json::array();
  for (const auto& m : renderer.built_pipelines()) j["pipelines"].push_back(m.name);
  j["validation"] = c.validation;
  j["validation_messages"] = messages;
  j["total_ms"] = ms_since(total_start);
  outputs.write_text(dir / (metrics_file + ".json"), j.dump(2) + "\n");
  outputs.write_text(dir / (metrics_file + ".md"), table);
  if (!c.json_path.empty()) outputs.write_text(c.json_path, j.dump(2) + "\n");
  outputs.commit();
  std::fprintf(stderr, "fcomb compare: wrote %zu images, %zu heatmaps, %s and %s.json to %s (%.0f ms)\n",
               runs.size(), runs.size() - 1, sheet_file.c_str(), metrics_file.c_str(), dir.string().c_str(),
               ms_since(total_start));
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
