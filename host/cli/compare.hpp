// What `fcomb compare` computes: one scene rendered once per model (shared geometry and renderer; one pipeline per
// model), error metrics and heatmaps against exact Blinn-Phong, a labelled contact sheet, and the table and JSON
// that describe it. Nothing here writes a file: the report holds every image, named, for the caller to write.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fcomb/vk/device.hpp"
#include "render/frame_setup.hpp"
#include "image/image_metrics.hpp"
#include "image/image_output.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"
#include "shading/shading_plan.hpp"
#include "image/tone_mapping.hpp"

namespace fcomb::render {

// The model every other is measured against: rendered first, even when not asked for.
inline constexpr const char* kCompareReference = "blinn_phong";

struct CompareOptions {
  std::vector<ShadingModel> models;  // duplicates dropped; the reference is put first
  ShadingOptions shading;            // every field but the model: source, shininess, normalize
  FrameOptions frame;
  DisplayTransform display;  // for the PNGs and the contact sheet only; metrics and heatmaps are on linear values
  uint32_t width = 0, height = 0;
  std::optional<double> heatmap_scale;  // the top of the heatmap ramp; default the largest max abs difference
  std::string scene_path;               // as given, for the JSON
};

struct CompareRun {
  ShadingModel model;
  ShadingPlan plan;
  FloatImage image;      // linear: what the metrics and heatmaps compare
  DisplayImage display;  // exposed and tone-mapped: the PNG and the contact sheet tile
  RenderTimings timings;
  ImageMetrics metrics;              // against the reference
  std::string image_file;            // "<scene>_<model>.png"
  std::optional<Rgb8Image> heatmap;  // none for the reference
  std::string heatmap_file;          // "<scene>_<model>_diff.png"; empty for the reference
};

// The contact sheet's file name, "<scene>_contact_sheet.png".
std::string contact_sheet_file(const Scene& scene);

// One plan per model, reference first, with its image_file and (but the reference) heatmap_file. Throws InputError /
// fcomb::DomainError as plan_shading does.
std::vector<CompareRun> plan_comparison(const Scene& scene, const CompareOptions& options);

struct NonFiniteRender {
  std::string model;
  std::size_t values = 0;
};

struct CompareReport {
  std::vector<CompareRun> runs;  // reference first
  // Set when a model rendered NaN or infinity: the comparison stopped there; nothing else below is filled.
  std::optional<NonFiniteRender> non_finite;
  double heatmap_scale = 0.0;
  Rgb8Image contact_sheet;
  std::string contact_sheet_file;                // "<scene>_contact_sheet.png"
  std::vector<std::string> pipelines;            // the pipelines built, ascending GLSL id
  nlohmann::json scene, device, frame, display;  // render_report's descriptions
};

struct CompareProgress {
  std::function<void()> rendering;                                     // set up; the renders start
  std::function<void(std::size_t index, const CompareRun&)> rendered;  // run `index` is rendered
};

// "n=80" or "n=5,36,80,256": the distinct exponents this plan was solved for.
std::string n_label(const ShadingPlan& plan);

// Renders `runs` (from plan_comparison) on `device`, then measures them, draws the heatmaps and the contact sheet.
// Throws InputError for a bad camera, light or ambient value (before any render).
CompareReport run_comparison(const vk::Device& device, VkSampleCountFlagBits samples, const Scene& scene,
                             std::vector<CompareRun> runs, const CompareOptions& options,
                             const CompareProgress& progress = {});

// The markdown table (stdout and <scene>_metrics.md) and the JSON (<scene>_metrics.json, without the caller's
// validation and total time).
std::string compare_table(const CompareReport& report);
nlohmann::json to_json(const CompareReport& report);

}  // namespace fcomb::render
