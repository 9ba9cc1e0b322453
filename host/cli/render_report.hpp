// The JSON description of a render (what --json writes): scene, size, samples, device, camera, lights, models,
// pipelines, coefficient sets and timings.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "fcomb/vk/device.hpp"
#include "render/frame_setup.hpp"
#include "shading/shading_plan.hpp"
#include "image/tone_mapping.hpp"

namespace fcomb::render {

nlohmann::json scene_json(const Scene& scene);
nlohmann::json frame_json(const PreparedFrame& frame, uint32_t width, uint32_t height, VkSampleCountFlagBits samples);
nlohmann::json plan_json(const Scene& scene, const ShadingPlan& plan);
nlohmann::json device_json(const vk::Device& device);
// The exposure and tone map (what the PNG and the viewer show; EXR and metrics stay linear).
nlohmann::json display_json(const DisplayTransform& transform);
// display_json plus what it did to one image: the clipped fraction and the fraction over 1 before the tone map.
nlohmann::json display_json(const DisplayTransform& transform, const DisplayImage& image);

// One line per pipeline and per (model, n) set, for --verbose.
std::string describe_plan(const Scene& scene, const ShadingPlan& plan);

}  // namespace fcomb::render
