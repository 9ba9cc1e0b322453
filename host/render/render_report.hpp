// The JSON description of a render (what --json writes): scene, size, samples, device, camera, lights, models,
// pipelines, coefficient sets and timings.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "fcomb/vk/device.hpp"
#include "render/frame_setup.hpp"
#include "render/shading_plan.hpp"

namespace fcomb::render {

nlohmann::json scene_json(const Scene& scene);
nlohmann::json frame_json(const PreparedFrame& frame, uint32_t width, uint32_t height, VkSampleCountFlagBits samples);
nlohmann::json plan_json(const Scene& scene, const ShadingPlan& plan);
nlohmann::json device_json(const vk::Device& device);

// One line per pipeline and per (model, n) set, for --verbose.
std::string describe_plan(const Scene& scene, const ShadingPlan& plan);

}  // namespace fcomb::render
