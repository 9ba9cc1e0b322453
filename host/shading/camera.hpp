// The view the image is rendered from: the file's camera, the command line's, or one framed around the scene.
#pragma once

#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace fcomb::render {

// --view: a fixed direction to look from, the box framed tightly (every corner inside the image with a 5 % margin).
//   automatic: the file's camera if it has one, else facing the bounds' largest face (along the thinnest axis, from
//              its + side: front for z, right for x, top for y) when that axis is under half the middle one, else
//              three_quarter; front +Z, back -Z, right +X, left -X, top +Y (image up -Z), three_quarter (1, 0.6, 2).
enum class ViewPreset { automatic, front, back, left, right, top, three_quarter };
std::optional<ViewPreset> parse_view_preset(const std::string& name);
const char* to_string(ViewPreset v);

struct CameraOverrides {
  // nullopt: the file's camera, else the bounding-sphere three-quarter framing below (the renderer's library
  // default, which the tests' scenes are framed with); a preset other than automatic overrides the file's camera.
  std::optional<ViewPreset> view;
  std::optional<glm::dvec3> eye;       // --camera-eye
  std::optional<glm::dvec3> target;    // --camera-target (default with --camera-eye: the bounds centre)
  std::optional<double> yfov_degrees;  // --fov, vertical
};

struct View {
  std::string origin;  // "file camera 'name'", "command line", "auto-framed"
  glm::dvec3 eye{0.0};
  glm::dvec3 forward{0.0, 0.0, -1.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  double yfov = 0.0;  // radians
  double znear = 0.0;
  double zfar = 0.0;
  glm::dmat4 view{1.0};
  glm::dmat4 projection{1.0};  // Vulkan clip space: y down, depth 0 (near) .. 1 (far)
  glm::dmat4 view_projection() const { return projection * view; }
};

inline constexpr double kDefaultYfovDegrees = 45.0;

// Priority: --camera-eye (with --camera-target or the bounds centre), else the file's camera, else auto-framing:
// the bounding sphere fills the vertical (or, for portrait images, horizontal) field of view with a 10 % margin,
// seen from the front-right-above direction (1, 0.6, 2) normalised, so the default view is the usual
// three-quarter one. --fov replaces the file's yfov too. Near and far planes hug the bounding sphere (a file
// camera keeps its znear and its zfar if it has one). Aspect = width / height of the image (a file camera's
// aspectRatio is ignored: the image size decides). Throws InputError for bad overrides (eye = target, fov
// outside (0, 179) degrees, non-finite values).
View make_view(const Scene& scene, const CameraOverrides& overrides, uint32_t width, uint32_t height);

// Right-handed look-at and the Vulkan perspective (y flipped, depth 0..1), in double.
glm::dmat4 look_at(const glm::dvec3& eye, const glm::dvec3& forward, const glm::dvec3& up);
glm::dmat4 perspective_vulkan(double yfov, double aspect, double znear, double zfar);

}  // namespace fcomb::render
