// Everything a frame needs besides the scene and the materials: view, lights and ambient, from the options the
// render and compare commands share.
#pragma once

#include <optional>

#include "shading/camera.hpp"
#include "shading/lighting.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"

namespace fcomb::render {

// Constant ambient radiance (times the base colour) so faces the light misses keep their shape; 0 disables it.
inline constexpr double kDefaultAmbient = 0.03;

struct FrameOptions {
  uint32_t width = 1024;
  uint32_t height = 768;
  CameraOverrides camera;
  LightOverrides light;
  double ambient = kDefaultAmbient;
};

struct PreparedFrame {
  FrameSettings settings;
  FrameLights lights;  // what was used, for reports
};

// Throws InputError for bad camera, light or ambient values.
PreparedFrame prepare_frame(const Scene& scene, const FrameOptions& options);

}  // namespace fcomb::render
