#include "render/frame_setup.hpp"

#include <cmath>

#include <fmt/format.h>

#include "scene/input_error.hpp"

namespace fcomb::render {

PreparedFrame prepare_frame(const Scene& scene, const FrameOptions& o) {
  if (!(o.ambient >= 0.0 && o.ambient <= kMaxRadiance)) {
    throw InputError(fmt::format("--ambient must be in [0, {:g}], not {}", kMaxRadiance, o.ambient));
  }
  PreparedFrame f;
  f.settings.view = make_view(scene, o.camera, o.width, o.height);
  f.lights = make_lights(scene, f.settings.view, o.light);
  f.settings.lights = f.lights.gpu;
  f.settings.ambient = glm::vec3(static_cast<float>(o.ambient));
  return f;
}

}  // namespace fcomb::render
