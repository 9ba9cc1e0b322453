#include "shading/camera.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "scene/input_error.hpp"

namespace fcomb::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// An up vector orthogonal to forward: world +Y unless forward is (nearly) vertical, then +Z or -Z.
glm::dvec3 orthogonal_up(const glm::dvec3& forward, const glm::dvec3& hint) {
  glm::dvec3 up = hint - glm::dot(hint, forward) * forward;
  if (glm::length(up) < 1e-6) {
    const glm::dvec3 alt =
        std::abs(forward.y) > 0.9 ? glm::dvec3(0.0, 0.0, forward.y > 0 ? 1.0 : -1.0) : glm::dvec3(0.0, 1.0, 0.0);
    up = alt - glm::dot(alt, forward) * forward;
  }
  return glm::normalize(up);
}

// Planes that enclose the bounding sphere from `eye` along `forward`, keeping near > 0 when the eye is inside.
void fit_planes(const Scene& scene, const glm::dvec3& eye, const glm::dvec3& forward, double& znear, double& zfar) {
  const double r = std::max(scene.bounds.radius(), 1e-6);
  const double d = glm::dot(scene.bounds.center() - eye, forward);
  zfar = std::max(d + 1.05 * r, 1e-3);
  znear = std::max(d - 1.05 * r, zfar * 1e-4);
}

// The distance along `dir` (unit, from the box centre towards the eye) at which every corner of the bounds lies
// inside the field of view with a 5 % margin.
double framing_distance(const Bounds& b, const glm::dvec3& dir, const glm::dvec3& up, double yfov, double aspect) {
  const glm::dvec3 right = glm::normalize(glm::cross(-dir, up));
  const glm::dvec3 u = glm::cross(right, -dir);
  const double ty = std::tan(yfov / 2.0) / 1.05;
  const double tx = ty * aspect;
  const glm::dvec3 c = b.center();
  double d = 1e-6;
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 p((k & 1) ? b.max.x : b.min.x, (k & 2) ? b.max.y : b.min.y, (k & 4) ? b.max.z : b.min.z);
    const glm::dvec3 q = p - c;
    const double z = glm::dot(q, dir);  // towards the eye
    d = std::max({d, z + std::abs(glm::dot(q, right)) / tx, z + std::abs(glm::dot(q, u)) / ty});
  }
  return d;
}

ViewPreset resolve_automatic(const Bounds& b) {
  const glm::dvec3 e = b.max - b.min;
  double ext[3] = {e.x, e.y, e.z};
  int thin = 0;
  for (int a = 1; a < 3; ++a) {
    if (ext[a] < ext[thin]) thin = a;
  }
  double sorted[3] = {ext[0], ext[1], ext[2]};
  std::sort(sorted, sorted + 3);
  if (!(ext[thin] < 0.5 * sorted[1])) return ViewPreset::three_quarter;
  return thin == 0 ? ViewPreset::right : thin == 1 ? ViewPreset::top : ViewPreset::front;
}

}  // namespace

std::optional<ViewPreset> parse_view_preset(const std::string& name) {
  for (ViewPreset v : {ViewPreset::automatic, ViewPreset::front, ViewPreset::back, ViewPreset::left, ViewPreset::right,
                       ViewPreset::top, ViewPreset::three_quarter}) {
    if (name == to_string(v)) return v;
  }
  return std::nullopt;
}

const char* to_string(ViewPreset v) {
  switch (v) {
    case ViewPreset::automatic: return "auto";
    case ViewPreset::front: return "front";
    case ViewPreset::back: return "back";
    case ViewPreset::left: return "left";
    case ViewPreset::right: return "right";
    case ViewPreset::top: return "top";
    case ViewPreset::three_quarter: return "three-quarter";
  }
  return "?";  // unreachable: every enumerator is listed, -Werror=switch holds new ones
}

glm::dmat4 look_at(const glm::dvec3& eye, const glm::dvec3& forward, const glm::dvec3& up) {
  const glm::dvec3 f = glm::normalize(forward);
  const glm::dvec3 s = glm::normalize(glm::cross(f, up));
  const glm::dvec3 u = glm::cross(s, f);
  glm::dmat4 m(1.0);
  m[0][0] = s.x;
  m[1][0] = s.y;
  m[2][0] = s.z;
  m[0][1] = u.x;
  m[1][1] = u.y;
  m[2][1] = u.z;
  m[0][2] = -f.x;
  m[1][2] = -f.y;
  m[2][2] = -f.z;
  m[3][0] = -glm::dot(s, eye);
  m[3][1] = -glm::dot(u, eye);
  m[3][2] = glm::dot(f, eye);
  return m;
}

glm::dmat4 perspective_vulkan(double yfov, double aspect, double znear, double zfar) {
  // View space looks down -Z; clip x right, y down (Vulkan framebuffer), z_ndc = 0 at near, 1 at far.
  const double t = 1.0 / std::tan(yfov / 2.0);
  glm::dmat4 p(0.0);
  p[0][0] = t / aspect;
  p[1][1] = -t;
  p[2][2] = zfar / (znear - zfar);
  p[2][3] = -1.0;
  p[3][2] = znear * zfar / (znear - zfar);
  return p;
}

View make_view(const Scene& scene, const CameraOverrides& o, uint32_t width, uint32_t height) {
  const double aspect = static_cast<double>(width) / static_cast<double>(height);
  if (o.yfov_degrees && !(std::isfinite(*o.yfov_degrees) && *o.yfov_degrees > 0.0 && *o.yfov_degrees < 179.0)) {
    throw InputError(fmt::format("--fov must be in (0, 179) degrees, not {}", *o.yfov_degrees));
  }
  if ((o.eye && !finite(*o.eye)) || (o.target && !finite(*o.target))) {
    throw InputError("--camera-eye and --camera-target must be finite");
  }
  if (o.target && !o.eye) throw InputError("--camera-target needs --camera-eye");
  View v;
  bool file_planes = false;
  if (o.eye) {
    const glm::dvec3 target = o.target.value_or(scene.bounds.center());
    if (glm::length(target - *o.eye) < 1e-9) throw InputError("--camera-eye and the target coincide");
    v.origin = "command line";
    v.eye = *o.eye;
    v.forward = glm::normalize(target - *o.eye);
    v.up = orthogonal_up(v.forward, glm::dvec3(0.0, 1.0, 0.0));
    v.yfov = glm::radians(o.yfov_degrees.value_or(kDefaultYfovDegrees));
  } else if (o.view && !(*o.view == ViewPreset::automatic && scene.camera)) {
    const ViewPreset preset = *o.view == ViewPreset::automatic ? resolve_automatic(scene.bounds) : *o.view;
    glm::dvec3 dir(0.0, 0.0, 1.0);
    glm::dvec3 up(0.0, 1.0, 0.0);
    switch (preset) {
      case ViewPreset::automatic:
      case ViewPreset::front: break;
      case ViewPreset::back: dir = {0.0, 0.0, -1.0}; break;
      case ViewPreset::left: dir = {-1.0, 0.0, 0.0}; break;
      case ViewPreset::right: dir = {1.0, 0.0, 0.0}; break;
      case ViewPreset::top:
        dir = {0.0, 1.0, 0.0};
        up = {0.0, 0.0, -1.0};
        break;
      case ViewPreset::three_quarter: dir = glm::normalize(glm::dvec3(1.0, 0.6, 2.0)); break;
    }
    v.origin = fmt::format("view {}{}", to_string(preset), *o.view == ViewPreset::automatic ? " (auto)" : "");
    v.yfov = glm::radians(o.yfov_degrees.value_or(kDefaultYfovDegrees));
    v.eye = scene.bounds.center() + framing_distance(scene.bounds, dir, up, v.yfov, aspect) * dir;
    v.forward = -dir;
    v.up = orthogonal_up(v.forward, up);
  } else if (scene.camera) {
    const Camera& c = *scene.camera;
    v.origin = fmt::format("file camera '{}'", c.name);
    v.eye = c.eye;
    v.forward = c.forward;
    v.up = c.up;
    v.yfov = o.yfov_degrees ? glm::radians(*o.yfov_degrees) : c.yfov;
    v.znear = c.znear;
    if (c.zfar) {
      v.zfar = *c.zfar;
      file_planes = true;
    }
  } else {
    v.origin = "auto-framed";
    v.yfov = glm::radians(o.yfov_degrees.value_or(kDefaultYfovDegrees));
    const double r = std::max(scene.bounds.radius(), 1e-6);
    // The narrower of the two fields of view decides; asin(r / d) = half-angle gives the distance.
    const double half = std::min(v.yfov / 2.0, std::atan(std::tan(v.yfov / 2.0) * aspect));
    const double distance = 1.1 * r / std::sin(half);
    const glm::dvec3 dir = glm::normalize(glm::dvec3(1.0, 0.6, 2.0));
    v.eye = scene.bounds.center() + distance * dir;
    v.forward = -dir;
    v.up = orthogonal_up(v.forward, glm::dvec3(0.0, 1.0, 0.0));
  }
  if (!file_planes) {
    double znear = 0.0;
    double zfar = 0.0;
    fit_planes(scene, v.eye, v.forward, znear, zfar);
    if (v.znear > 0.0) {
      // A file camera without zfar: its znear is required by glTF and kept, the far plane hugs the bounds.
      v.zfar = std::max(zfar, 2.0 * v.znear);
    } else {
      v.znear = znear;
      v.zfar = zfar;
    }
  }
  v.view = look_at(v.eye, v.forward, v.up);
  v.projection = perspective_vulkan(v.yfov, aspect, v.znear, v.zfar);
  return v;
}

}  // namespace fcomb::render
