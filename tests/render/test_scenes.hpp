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
