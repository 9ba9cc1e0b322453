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
  // Optional attributes (gltf_attributes.hpp): empty when the file has none, else one per position, finite.
  std::vector<glm::vec2> texcoords[2];  // TEXCOORD_0, TEXCOORD_1
  std::vector<glm::vec4> colors;        // COLOR_0 as linear RGBA (alpha 1 for VEC3)
  std::vector<glm::vec4> tangents;      // TANGENT: xyz unit, w = +-1 (bitangent sign)
  bool generated_normals = false;
  Bounds bounds;  // local space
};

// KHR_texture_transform as the 3x3 uv matrix it defines (translation * rotation * scale), rows 0 and 1.
struct UvTransform {
  glm::vec3 row0{1.0f, 0.0f, 0.0f};
  glm::vec3 row1{0.0f, 1.0f, 0.0f};
};

// A material's reference to Scene::textures: which texture, which TEXCOORD_n, and its transform.
struct TextureRef {
  uint32_t texture = 0;
  uint32_t texcoord = 0;  // 0 or 1
  UvTransform transform;
  float scale = 1.0f;  // normalTexture.scale, occlusionTexture.strength; 1 otherwise
};

enum class AlphaMode { opaque, mask, blend };

struct Material {
  std::string name;
  glm::vec3 base_color{1.0f};  // linear, from pbrMetallicRoughness.baseColorFactor
  float alpha = 1.0f;          // baseColorFactor's alpha (used by MASK; BLEND renders opaque, docs/rendering.md)
  double roughness = 1.0;      // glTF roughnessFactor, default 1
  double metallic = 1.0;       // glTF metallicFactor, default 1 (the glTF shading mode reads it)
  glm::vec3 emissive{0.0f};    // emissiveFactor x KHR_materials_emissive_strength's emissiveStrength
  AlphaMode alpha_mode = AlphaMode::opaque;
  float alpha_cutoff = 0.5f;
  bool double_sided = false;                             // false: back faces are culled
  std::optional<TextureRef> base_color_texture;          // sRGB
  std::optional<TextureRef> metallic_roughness_texture;  // roughness in G, metalness in B, linear
  std::optional<TextureRef> normal_texture;              // tangent space, linear
  std::optional<TextureRef> emissive_texture;            // sRGB
  std::optional<TextureRef> occlusion_texture;           // R, linear
  bool has_textures() const {
    return base_color_texture || metallic_roughness_texture || normal_texture || emissive_texture || occlusion_texture;
  }
  bool unlit = false;                // KHR_materials_unlit: the base colour is the radiance (--shading gltf)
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

// glTF sampler state (the spec's GL enums): magFilter 9728 NEAREST / 9729 LINEAR, minFilter adds the 9984..9987
// mipmap modes, wrap 33071 CLAMP_TO_EDGE / 33648 MIRRORED_REPEAT / 10497 REPEAT. 0: the sampler left it undefined.
struct Sampler {
  int mag_filter = 0;
  int min_filter = 0;
  int wrap_s = 10497;
  int wrap_t = 10497;
  bool operator==(const Sampler&) const = default;
};

// A decoded image: RGBA, 8 bits per channel, rows top to bottom (glTF uv (0, 0) is the top-left texel).
struct TextureImage {
  std::string name;  // "image N 'uri'" for messages
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> rgba;
  // 16-bit sources only: the full-precision RGBA, which the linear slots (metallic-roughness, normal, occlusion)
  // upload as R16G16B16A16_UNORM; `rgba` then holds its rounding to 8 bits, for the sRGB slots (Vulkan has no
  // 16-bit sRGB format) and where the device cannot filter 16-bit UNORM.
  std::vector<uint16_t> rgba16;
};

struct Texture {
  uint32_t image = 0;    // index into Scene::images
  uint32_t sampler = 0;  // index into Scene::samplers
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
  std::vector<Texture> textures;     // only those a material references
  std::vector<TextureImage> images;  // decoded, only those a texture references
  std::vector<Sampler> samplers;     // distinct, only those a texture references
  std::vector<DrawInstance> instances;
  std::vector<Light> lights;                    // empty: the renderer adds its default key light
  std::optional<Camera> camera;                 // the first perspective camera node in traversal order
  Bounds bounds;                                // world space, over every instance
  std::vector<std::string> warnings;            // recoverable oddities (regenerated normals, skipped degenerate nodes)
  std::vector<std::string> ignored_extensions;  // extensionsUsed that fcomb does not implement (each warned once)
  std::vector<SkippedPrimitive> skipped_primitives;  // each once, however many nodes use its mesh
  std::vector<std::filesystem::path> input_files;  // the files it was read from (canonical): no output may replace one
};

}  // namespace fcomb::render
