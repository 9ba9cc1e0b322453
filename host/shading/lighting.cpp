#include "shading/lighting.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "scene/input_error.hpp"

namespace fcomb::render {

gpu_layout::Light to_gpu(const Light& l) {
  gpu_layout::Light g{};
  const auto put = [](float(&dst)[4], const glm::dvec3& v, double w) {
    dst[0] = static_cast<float>(v.x);
    dst[1] = static_cast<float>(v.y);
    dst[2] = static_cast<float>(v.z);
    dst[3] = static_cast<float>(w);
  };
  switch (l.type) {
    case LightType::directional:
      put(g.position, glm::dvec3(0.0), gpu_layout::kLightDirectional);
      put(g.direction, -l.direction, 0.0);  // the shader wants the direction towards the light
      break;
    case LightType::point:
      put(g.position, l.position, gpu_layout::kLightPoint);
      put(g.direction, l.direction, 0.0);
      break;
    case LightType::spot: {
      put(g.position, l.position, gpu_layout::kLightSpot);
      put(g.direction, l.direction, 0.0);
      const double cos_outer = std::cos(l.outer_cone);
      const double cos_inner = std::cos(l.inner_cone);
      g.cone[0] = static_cast<float>(cos_outer);
      g.cone[1] = static_cast<float>(1.0 / std::max(cos_inner - cos_outer, 1e-4));
      break;
    }
  }
  put(g.radiance, l.color * l.intensity, l.range);
  return g;
}

FrameLights make_lights(const Scene& scene, const View& view, const LightOverrides& o) {
  if (o.intensity && !(std::isfinite(*o.intensity) && *o.intensity >= 0.0)) {
    throw InputError(fmt::format("--light-intensity must be finite and >= 0, not {}", *o.intensity));
  }
  FrameLights out;
  if (o.direction || scene.lights.empty()) {
    glm::dvec3 towards;
    if (o.direction) {
      const double len = glm::length(*o.direction);
      if (!std::isfinite(len) || len < 1e-12) throw InputError("--light-dir must be a finite non-zero vector");
      towards = *o.direction / len;
      out.origin = "command line";
    } else {
      const glm::dvec3 right = glm::normalize(glm::cross(view.forward, view.up));
      towards = glm::normalize(-0.4 * right + 0.6 * view.up - 0.7 * view.forward);
      out.origin = "default key light";
    }
    const double intensity = o.intensity.value_or(kDefaultLightIntensity);
    auto add = [&](const std::string& name, const glm::dvec3& to_light, double share) {
      Light l;
      l.name = name;
      l.type = LightType::directional;
      l.direction = -glm::normalize(to_light);
      l.intensity = intensity * share;
      out.lights.push_back(l);
    };
    if (!o.direction && o.defaults == DefaultLights::rig) {
      out.origin = "default light rig";
      const glm::dvec3 right = glm::normalize(glm::cross(view.forward, view.up));
      add("rig key", towards, 0.8);
      add("rig fill", 0.7 * right - 0.2 * view.up - 0.7 * view.forward, 0.35);
      add("rig back", 0.2 * right + 0.7 * view.up + 0.7 * view.forward, 0.6);
    } else {
      add(out.origin, towards, 1.0);
    }
  } else {
    out.origin = "file";
    out.lights = scene.lights;
    if (o.intensity) {
      for (Light& l : out.lights) l.intensity *= *o.intensity;
    }
  }
  if (out.lights.size() > gpu_layout::kMaxLights) {
    throw InputError(
        fmt::format("the scene has {} lights; at most {} are supported", out.lights.size(), gpu_layout::kMaxLights));
  }
  for (const Light& l : out.lights) {
    // Radiance reaches the shader as float and is multiplied by the specular scale (up to (n + 2) / 2 = 5001) and
    // the colour: beyond kMaxRadiance a product could overflow to infinity, which would only show as a failed check
    // after the render. Refused here, before any work.
    const double peak = std::max({l.color.r, l.color.g, l.color.b}) * l.intensity;
    if (!(peak <= kMaxRadiance)) {
      throw InputError(fmt::format("light '{}' has radiance {:g} (colour x intensity{}); at most {:g} is supported",
                                   l.name, peak, o.intensity ? " x --light-intensity" : "", kMaxRadiance));
    }
    out.gpu.push_back(to_gpu(l));
  }
  return out;
}

}  // namespace fcomb::render
