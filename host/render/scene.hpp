// The renderer's scene: plain data, validated, in the units and conventions of glTF 2.0 (metres, right-handed,
// +Y up, cameras and lights looking along their local -Z). Built by scene_loader from a file or by tests directly.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace fcomb::render {

struct Bounds {
  glm::dvec3 min{std::numeric_limits<double>::max()};
  glm::dvec3 max{-std::numeric_limits<double>::max()};
  bool empty() const { return min.x > max.x; }
  void extend(const glm::dvec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  glm::dvec3 center() const { return 0.5 * (min + max); }
  double radius() const { return 0.5 * glm::length(max - min); }  // of the bounding sphere around the box
};

// One triangle-list primitive in its mesh's local space. Every index is < positions.size(), positions and
// normals are finite, normals are unit length.
struct MeshPrimitive {
  std::string name;  // "mesh[/primitive]" for messages
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  // from the file, or generated (area-weighted) when it had none
  std::vector<uint32_t> indices;   // 3 per triangle
  bool generated_normals = false;
  Bounds bounds;  // local space
};

struct Material {
  std::string name;
  glm::vec3 base_color{1.0f};        // linear, from pbrMetallicRoughness.baseColorFactor (alpha ignored: opaque)
  double roughness = 1.0;            // glTF roughnessFactor, default 1
  std::optional<double> shininess;   // extras.fcomb.shininess when present
  std::optional<std::string> model;  // extras.fcomb.model when present (a model name, checked later)
};

// A primitive in the file that is not drawn: POINTS and LINES have no surface to shade with a lobe, and one
// without POSITION is skipped as the spec advises. Listed in the render JSON and the warnings rather than refusing
// the scene.
struct SkippedPrimitive {
  std::size_t mesh = 0;
  std::size_t primitive = 0;
  std::string mode;    // "POINTS", "LINES", "LINE_LOOP", "LINE_STRIP", or a triangle mode without POSITION
  std::string reason;  // "LINES is not drawn (no surface to shade)", "no POSITION attribute"
};

// One primitive placed in the world by its node's accumulated transform.
struct DrawInstance {
  uint32_t primitive = 0;
  uint32_t material = 0;  // index into Scene::materials (the glTF default material is appended when needed)
  glm::dmat4 world{1.0};
};

enum class LightType { directional, point, spot };

struct Light {
  std::string name;
  LightType type = LightType::directional;
  glm::dvec3 color{1.0};
  double intensity = 1.0;   // lux for directional, candela for point and spot (KHR_lights_punctual)
  double range = 0.0;       // 0: unlimited
  double inner_cone = 0.0;  // spot only, radians
  double outer_cone = 0.7853981633974483;
  glm::dvec3 position{0.0};              // world, point and spot
  glm::dvec3 direction{0.0, 0.0, -1.0};  // world, unit, the direction the light travels (directional and spot)
};

struct Camera {
  std::string name;
  glm::dvec3 eye{0.0};
  glm::dvec3 forward{0.0, 0.0, -1.0};  // unit
  glm::dvec3 up{0.0, 1.0, 0.0};        // unit, orthogonal to forward
  double yfov = 0.7853981633974483;    // radians
  double znear = 0.01;
  std::optional<double> zfar;  // none: derived from the scene bounds
};

struct Scene {
  std::string name;  // file stem, used for output names
  std::vector<MeshPrimitive> primitives;
  std::vector<Material> materials;
  std::vector<DrawInstance> instances;
  std::vector<Light> lights;          // empty: the renderer adds its default key light
  std::optional<Camera> camera;       // the first perspective camera node in traversal order
  Bounds bounds;                      // world space, over every instance
  std::vector<std::string> warnings;  // recoverable oddities (regenerated normals, skipped degenerate nodes)
  std::vector<SkippedPrimitive> skipped_primitives;  // each once, however many nodes use its mesh
  std::vector<std::filesystem::path> input_files;  // the files it was read from (canonical): no output may replace one
};

}  // namespace fcomb::render
