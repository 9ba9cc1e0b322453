// The lights a frame is shaded with: the file's KHR_lights_punctual lights, or the command line's, or a default key
// light, converted to the shader's block.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "shading/camera.hpp"
#include "gpu/gpu_layout.hpp"
#include "scene/scene.hpp"

namespace fcomb::render {

// What lights a scene without lights of its own (and without --light-dir) gets.
//   key: one directional key light from the viewer's upper left (the paper's Fig. 8 set-up);
//   rig: as glTF viewers light every side of an asset: the key (0.8 of the intensity), a fill from the lower right
//        front (0.35) and a back light from above behind (0.6), all directional and fixed to the view.
enum class DefaultLights { key, rig };

struct LightOverrides {
  std::optional<glm::dvec3> direction;  // --light-dir: world direction TOWARDS the light (where it shines from)
  std::optional<double> intensity;      // --light-intensity
  DefaultLights defaults = DefaultLights::key;
};

// pi: a white Lambert surface facing the light has radiance 1 (shade.frag divides both terms by pi).
inline constexpr double kDefaultLightIntensity = 3.14159265358979323846;
// The largest radiance (a light's colour x intensity, or --ambient) the renderer takes: float32 keeps every
// product with the specular scale ((n + 2) / 2 <= 5001), the colour and the cosines finite far beyond it.
inline constexpr double kMaxRadiance = 1e9;

struct FrameLights {
  std::string origin;         // "file", "command line", "default key light", "default light rig"
  std::vector<Light> lights;  // world space, what was used (for --json)
  std::vector<gpu_layout::Light> gpu;
};

// --light-dir replaces the file's lights with one white directional light of --light-intensity (default pi).
// Without it, the file's lights are used, each scaled by --light-intensity if given; a file without lights gets a
// white directional key light of intensity pi (or --light-intensity) from the upper left behind the camera:
// towards-light direction -0.4 right + 0.6 up + 0.7 back in the view's frame. Throws InputError for a zero or
// non-finite direction, a negative or non-finite intensity, or more than gpu_layout::kMaxLights lights.
FrameLights make_lights(const Scene& scene, const View& view, const LightOverrides& overrides);

gpu_layout::Light to_gpu(const Light& light);

}  // namespace fcomb::render
