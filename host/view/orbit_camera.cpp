#include "view/orbit_camera.hpp"

#include <algorithm>
#include <cmath>

namespace fcomb::view {
namespace {

constexpr double kRadiansPerPixel = 0.008;
constexpr double kMaxPitch = 1.5;  // radians, ~86 degrees: make_view's up vector stays well defined
constexpr double kZoomPerStep = 0.9;

}  // namespace

OrbitCamera::OrbitCamera(const render::Scene& scene, const render::CameraOverrides& initial, uint32_t width,
                         uint32_t height)
    : scene_(scene), initial_(initial), width_(width), height_(height) {
  (void)render::make_view(scene_, initial_, width_, height_);  // bad overrides fail here, before any window
}

render::CameraOverrides OrbitCamera::overrides() const {
  if (!moved_) return initial_;
  render::CameraOverrides o;
  o.eye = eye();
  o.target = target_;
  o.yfov_degrees = yfov_degrees_;
  return o;
}

void OrbitCamera::resize(uint32_t width, uint32_t height) {
  width_ = width;
  height_ = height;
}

void OrbitCamera::start_orbit() {
  if (moved_) return;
  const render::View v = render::make_view(scene_, initial_, width_, height_);
  if (initial_.target) {
    target_ = *initial_.target;
  } else if (initial_.eye) {
    target_ = scene_.bounds.center();  // make_view's default target
  } else {
    // File camera or auto-framing: the point on the view axis nearest the scene centre (the centre itself when
    // auto-framed), so the first drag turns about what the user is looking at.
    const double r = std::max(scene_.bounds.radius(), 1e-6);
    const double along = std::max(glm::dot(scene_.bounds.center() - v.eye, v.forward), 0.1 * r);
    target_ = v.eye + along * v.forward;
  }
  const glm::dvec3 offset = v.eye - target_;
  distance_ = std::max(glm::length(offset), 1e-9);
  yaw_ = std::atan2(offset.x, offset.z);
  pitch_ = std::clamp(std::asin(std::clamp(offset.y / distance_, -1.0, 1.0)), -kMaxPitch, kMaxPitch);
  yfov_degrees_ = glm::degrees(v.yfov);
  moved_ = true;
}

glm::dvec3 OrbitCamera::eye() const {
  const glm::dvec3 dir(std::cos(pitch_) * std::sin(yaw_), std::sin(pitch_), std::cos(pitch_) * std::cos(yaw_));
  return target_ + distance_ * dir;
}

void OrbitCamera::orbit(double dx_pixels, double dy_pixels) {
  start_orbit();
  yaw_ -= dx_pixels * kRadiansPerPixel;
  pitch_ = std::clamp(pitch_ + dy_pixels * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::zoom(double steps) {
  start_orbit();
  const double r = std::max(scene_.bounds.radius(), 1e-6);
  distance_ = std::clamp(distance_ * std::pow(kZoomPerStep, steps), 0.05 * r, 100.0 * r);
}

}  // namespace fcomb::view
