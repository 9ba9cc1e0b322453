// glTF files written by the tests themselves (so they do not depend on assets/): a UV sphere with one material,
// optionally a directional light and a perspective camera, as .gltf (buffer embedded as a data URI) or .glb.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace fcomb::render::test {

struct SphereSceneDesc {
  double radius = 1.0;
  uint32_t segments = 96;  // longitude
  uint32_t rings = 48;     // latitude
  bool normals = true;     // false: the renderer must generate them
  std::array<double, 3> base_color{0.2, 0.3, 0.6};
  std::optional<double> shininess = 80.0;  // extras.fcomb.shininess
  double roughness = 0.5;
  // Directional light: the direction it travels (world). None: no KHR_lights_punctual.
  std::optional<std::array<double, 3>> light_travel{};
  double light_intensity = 3.14159265358979323846;
  // Camera on +Z at this distance looking at the origin, yfov in radians. None: no camera.
  std::optional<double> camera_distance{};
  double yfov = 0.6;
  // Several spheres in a row along x (each `radius`, 2.5 radius apart) with their own shininess, one material each.
  std::vector<double> row_shininess{};
};

// The document and its binary buffer (positions, normals, uint32 indices).
struct GltfDoc {
  nlohmann::json json;
  std::vector<uint8_t> bin;
};

GltfDoc sphere_scene(const SphereSceneDesc& desc);
void write_gltf(const std::filesystem::path& path, const GltfDoc& doc);  // buffer as base64 data URI
void write_glb(const std::filesystem::path& path, const GltfDoc& doc);

// The standard test scene: sphere, light from the upper left front, camera at distance 4.
SphereSceneDesc standard_sphere();

}  // namespace fcomb::render::test

namespace fcomb::render::test {

// An RGBA8 image, rows top to bottom, and an uncompressed (stored-deflate) PNG of it, so the tests need no encoder.
struct TestImage {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> rgba;
  static TestImage solid(uint32_t w, uint32_t h, std::array<uint8_t, 4> c);
  void set(uint32_t x, uint32_t y, std::array<uint8_t, 4> c);
};
std::vector<uint8_t> encode_png(const TestImage& image);
// A 16-bit RGBA PNG of width x height channels (rgba16: 4 per pixel, rows top to bottom).
std::vector<uint8_t> encode_png16(uint32_t width, uint32_t height, const std::vector<uint16_t>& rgba16);
// A PNG whose header claims width x height followed by a few bytes of image data (for the size limit's test).
std::vector<uint8_t> png_header_only(uint32_t width, uint32_t height);

// How a texture reaches the file.
enum class ImageSource { data_uri, external_file, buffer_view };

struct QuadTexture {
  TestImage image;
  int mag_filter = 9728;  // NEAREST: exact texel colours at known places
  int min_filter = 9728;
  int wrap = 10497;
  std::optional<std::array<double, 2>> transform_offset{};  // KHR_texture_transform offset
  std::optional<std::array<double, 2>> transform_scale{};
  std::optional<double> transform_rotation{};  // radians
  std::optional<int> transform_tex_coord{};    // the extension's texCoord override
  int tex_coord = 0;                           // textureInfo.texCoord
  double scale = 1.0;                          // normalTexture.scale, occlusionTexture.strength
  std::optional<std::vector<uint8_t>> png{};   // these PNG bytes instead of encode_png(image)
};

// A 2 x 2 quad in the z = 0 plane facing +Z (uv (0, 0) at its top-left corner, (1, 1) at the bottom-right), camera
// on +Z at distance 3 looking at it, a directional light travelling along -Z (straight onto it).
struct QuadSceneDesc {
  std::array<double, 4> base_color{1.0, 1.0, 1.0, 1.0};
  double roughness = 0.5;
  double metallic = 0.0;              // metallicFactor
  std::optional<double> shininess{};  // extras.fcomb.shininess
  std::array<double, 3> emissive{0.0, 0.0, 0.0};
  std::optional<QuadTexture> base_color_texture{};
  std::optional<QuadTexture> metallic_roughness_texture{};
  std::optional<QuadTexture> normal_texture{};
  std::optional<QuadTexture> emissive_texture{};
  std::optional<QuadTexture> occlusion_texture{};
  std::string alpha_mode = "OPAQUE";
  double alpha_cutoff = 0.5;
  bool double_sided = false;
  bool tangents = false;                                 // TANGENT (1, 0, 0, 1)
  bool uv1_mirrored = false;                             // TEXCOORD_1 = (1 - u, v)
  std::optional<std::array<uint8_t, 4>> vertex_color{};  // COLOR_0 as normalized UNSIGNED_BYTE VEC4, every vertex
  bool camera_behind = false;                            // camera on -Z, looking at the quad's back
  double light_elevation_deg = 0.0;  // > 0: the light comes from above (+Y), tilted this far from the quad's normal
  bool light_behind = false;         // the light travels along +Z, onto the quad's back (elevation as above)
  ImageSource source = ImageSource::data_uri;
  std::string image_prefix = "tex";  // external_file: images are <prefix><n>.png
  uint32_t subdivisions = 1;         // quads per side (a finer mesh gives the highlight per-vertex detail)
};

// The document; for ImageSource::external_file also the files to write beside it (name -> bytes).
struct QuadScene {
  GltfDoc doc;
  std::vector<std::pair<std::string, std::vector<uint8_t>>> files;
};
QuadScene quad_scene(const QuadSceneDesc& desc);
// Writes the .gltf (buffer as a data URI) and any external images beside it.
void write_quad_scene(const std::filesystem::path& path, const QuadScene& scene);

}  // namespace fcomb::render::test
