// The viewer's camera: exactly `fcomb render`'s view (the same CameraOverrides through make_view) until the user
// drags or zooms; from then on an orbit around a target point, handed to make_view as --camera-eye/--camera-target
// so the near/far planes, the up vector and the view-relative default light follow the same rules as `render`.
// A file camera's roll is lost once orbiting starts (the orbit keeps world +Y up).
#pragma once

#include <optional>

#include "shading/camera.hpp"
#include "scene/scene.hpp"

namespace fcomb::view {

class OrbitCamera {
 public:
  // `scene` must outlive the camera. Throws render::InputError for bad overrides (checked by make_view).
  OrbitCamera(const render::Scene& scene, const render::CameraOverrides& initial, uint32_t width, uint32_t height);

  // The overrides that reproduce the current view with `fcomb render` (the initial ones until moved).
  render::CameraOverrides overrides() const;
  bool moved() const { return moved_; }

  // Drag in window pixels: horizontal turns around world +Y, vertical tilts (clamped short of the poles).
  void orbit(double dx_pixels, double dy_pixels);
  // Mouse wheel steps: each step moves 10 % closer (positive) or further (negative).
  void zoom(double steps);
  void reset() { moved_ = false; }
  // The image size changed: auto-framing depends on the aspect, so the orbit starts from the new initial view.
  void resize(uint32_t width, uint32_t height);

 private:
  void start_orbit();
  glm::dvec3 eye() const;

  const render::Scene& scene_;
  render::CameraOverrides initial_;
  uint32_t width_;
  uint32_t height_;
  bool moved_ = false;
  glm::dvec3 target_{0.0};
  double yaw_ = 0.0;    // around +Y, 0 = looking along -Z
  double pitch_ = 0.0;  // elevation of the eye above the target
  double distance_ = 1.0;
  double yfov_degrees_ = render::kDefaultYfovDegrees;
};

}  // namespace fcomb::view
