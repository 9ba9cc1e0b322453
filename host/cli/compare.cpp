#include "cli/compare.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "image/contact_sheet.hpp"
#include "image/heatmap.hpp"
#include "image/text.hpp"
#include "cli/render_report.hpp"

namespace fcomb::render {
namespace {

std::string psnr_text(const std::optional<double>& p) { return p ? fmt::format("{:.2f}", *p) : "inf"; }

}  // namespace

std::string n_label(const ShadingPlan& plan) {
  // Materials whose roughness texture drives n show "per-pixel", not the factor's n their set holds.
  std::vector<double> ns;
  bool per_pixel = false;
  const bool per_material = plan.per_pixel_n.size() == plan.material_set.size() && !plan.material_set.empty();
  if (per_material) {
    for (std::size_t i = 0; i < plan.material_set.size(); ++i) {
      if (plan.per_pixel_n[i]) {
        per_pixel = true;
      } else {
        ns.push_back(plan.sets[plan.material_set[i]].n);
      }
    }
  } else {
    for (const auto& s : plan.sets) ns.push_back(s.n);
  }
  std::sort(ns.begin(), ns.end());
  ns.erase(std::unique(ns.begin(), ns.end()), ns.end());
  std::string out = "n=";
  for (std::size_t i = 0; i < ns.size(); ++i) out += (i ? "," : "") + short_number(ns[i]);
  if (per_pixel) out += ns.empty() ? "per-pixel" : ",per-pixel";
  return out;
}

std::string contact_sheet_file(const Scene& scene) { return fmt::format("{}_contact_sheet.png", scene.name); }

std::vector<CompareRun> plan_comparison(const Scene& scene, const CompareOptions& options) {
  std::vector<ShadingModel> models;
  for (const auto& m : options.models) {
    if (std::find(models.begin(), models.end(), m) == models.end()) models.push_back(m);
  }
  // The metrics are against exact Blinn-Phong: render it first even when not asked for.
  const ShadingModel reference = *parse_shading_model(kCompareReference);
  models.erase(std::remove(models.begin(), models.end(), reference), models.end());
  models.insert(models.begin(), reference);
  std::vector<CompareRun> runs;
  for (const auto& m : models) {
    ShadingOptions shading = options.shading;
    shading.default_model = m;
    shading.force_model = true;
    shading.fallback_to_exact = true;  // f_kub has no paper_fit: compare it with its exact coefficients
    runs.push_back({m, plan_shading(scene, shading), {}, {}, {}, {}, {}, {}, {}});
    // The file names are known now, so the command can stage (and check) them before the renders.
    runs.back().image_file = fmt::format("{}_{}.png", scene.name, m.name);
    if (runs.size() > 1) runs.back().heatmap_file = fmt::format("{}_{}_diff.png", scene.name, m.name);
  }
  return runs;
}

CompareReport run_comparison(const vk::Device& device, VkSampleCountFlagBits samples, const Scene& scene,
                             std::vector<CompareRun> runs, const CompareOptions& options,
                             const CompareProgress& progress) {
  (void)label_font();  // the labels' font: missing fails before anything is rendered
  CompareReport report;
  report.runs = std::move(runs);
  const PreparedFrame frame = prepare_frame(scene, options.frame);
  Renderer renderer(device, scene, options.width, options.height, samples);
  if (progress.rendering) progress.rendering();

  for (std::size_t i = 0; i < report.runs.size(); ++i) {
    CompareRun& r = report.runs[i];
    RenderOutput out = renderer.render(frame.settings, r.plan);
    r.image = std::move(out.image);
    r.timings = out.timings;
    if (progress.rendered) progress.rendered(i, r);
    if (const std::size_t bad = r.image.non_finite_count(); bad > 0) {
      report.non_finite = NonFiniteRender{r.model.name, bad};
      return report;
    }
  }
  device.wait_idle();

  const CompareRun& reference = report.runs.front();
  const FloatImage& ref = reference.image;
  double scale = 0.0;
  for (CompareRun& r : report.runs) {
    // Linear values: an error inside a highlight above 1 is measured, whatever the display does with it.
    r.metrics = compare_images(r.image, ref);
    r.display = apply_display_transform(r.image, options.display);
    scale = std::max(scale, r.metrics.max_abs);
  }
  if (options.heatmap_scale) scale = *options.heatmap_scale;
  if (scale <= 0.0) scale = 1.0 / 255.0;  // every model equals the reference: any positive scale shows black
  report.heatmap_scale = scale;

  std::vector<SheetColumn> columns;
  for (CompareRun& r : report.runs) {
    SheetColumn col{fmt::format("{} {}", r.model.name, n_label(r.plan)), r.display.image, std::nullopt, ""};
    if (!(r.model == reference.model)) {
      const auto diff = max_channel_difference(r.image, ref);
      r.heatmap =
          heatmap(diff, r.image.width, r.image.height, scale, "|" + r.model.name + " - blinn_phong| max channel");
      col.heatmap = r.heatmap;
      col.heatmap_label = fmt::format("max {} psnr {}", short_number(r.metrics.max_abs), psnr_text(r.metrics.psnr_db));
    }
    columns.push_back(std::move(col));
  }
  report.contact_sheet_file = contact_sheet_file(scene);
  report.contact_sheet = contact_sheet(columns, fmt::format("{}: specular models vs exact blinn_phong, heatmap "
                                                            "scale 0..{}",
                                                            scene.name, short_number(scale)));
  for (const auto& m : renderer.built_pipelines()) report.pipelines.push_back(m.name);
  report.scene = scene_json(scene);
  report.scene["path"] = options.scene_path;
  report.device = device_json(device);
  report.frame = frame_json(frame, options.width, options.height, samples);
  report.display = display_json(options.display);
  return report;
}

std::string compare_table(const CompareReport& report) {
  std::string table =
      "| model | n | source | max abs | mean abs | RMSE | PSNR (dB) | pixels > 1/255 | PNG clipped |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (const CompareRun& r : report.runs) {
    const auto& m = r.metrics;
    table +=
        fmt::format("| {} | {} | {} | {:.4g} | {:.4g} | {:.4g} | {} | {:.2f} % | {:.2f} % |\n", r.model.name,
                    n_label(r.plan).substr(2), to_string(r.plan.sets.front().source), m.max_abs, m.mean_abs, m.rmse,
                    psnr_text(m.psnr_db), 100.0 * m.pixels_over_1_255, 100.0 * r.display.clipped_fraction());
  }
  return table;
}

nlohmann::json to_json(const CompareReport& report) {
  nlohmann::json jm = nlohmann::json::array();
  for (const CompareRun& r : report.runs) {
    const auto& m = r.metrics;
    std::vector<double> ns;
    for (const auto& s : r.plan.sets) ns.push_back(s.n);
    jm.push_back({{"model", r.model.name},
                  {"n", ns},
                  {"source", std::string(to_string(r.plan.sets.front().source))},
                  {"image", r.image_file},
                  {"heatmap", r.heatmap_file.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.heatmap_file)},
                  {"max_abs", m.max_abs},
                  {"mean_abs", m.mean_abs},
                  {"rmse", m.rmse},
                  {"psnr_db", m.psnr_db ? nlohmann::json(*m.psnr_db) : nlohmann::json(nullptr)},
                  {"pixels_over_1_255", m.pixels_over_1_255},
                  {"clipped_fraction", r.display.clipped_fraction()},
                  {"exposed_over_1_fraction", r.display.exposed_over_1_fraction()},
                  {"render_ms", r.timings.submit_ms},
                  {"render_gpu_ms", r.timings.gpu_ms < 0 ? nlohmann::json(nullptr) : nlohmann::json(r.timings.gpu_ms)},
                  {"pipeline_ms", r.timings.pipelines_ms}});
  }
  nlohmann::json j;
  j["scene"] = report.scene;
  j["reference"] = kCompareReference;
  j["definitions"] = {
      {"values",
       "linear-light RGB as rendered (not clamped; before exposure and tone map), every pixel, three channels"},
      {"max_abs", "max |model - blinn_phong|"},
      {"mean_abs", "mean |model - blinn_phong|"},
      {"rmse", "sqrt(mean (model - blinn_phong)^2)"},
      {"psnr_db", "10 log10(1 / MSE), peak 1 (values may exceed it); null = infinite (identical images)"},
      {"pixels_over_1_255", "fraction of pixels whose largest channel difference exceeds 1/255"},
      {"heatmap", "per pixel max over RGB of |difference|, inferno ramp from 0 to heatmap_scale (saturating)"},
      {"clipped_fraction",
       "fraction of the model's PNG pixels with any channel > 1 after exposure and tone map, before 8-bit encoding"},
      {"exposed_over_1_fraction", "fraction with any channel > 1 after exposure, before the tone map"}};
  j["heatmap_scale"] = report.heatmap_scale;
  j["contact_sheet"] = report.contact_sheet_file;
  j["device"] = report.device;
  j["frame"] = report.frame;
  j["display"] = report.display;
  j["models"] = jm;
  j["pipelines"] = report.pipelines;
  return j;
}

}  // namespace fcomb::render
