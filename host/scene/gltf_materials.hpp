// A glTF material's textures, alpha mode, emission and sidedness (glTF 2.0 specification, section "Materials", and
// KHR_texture_transform), read into a render::Material, with the textures, decoded images and distinct samplers they
// reference appended to the Scene once each.
#pragma once

#include <map>
#include <string>

#include "scene/scene.hpp"

namespace tinygltf {
class Model;
struct Material;
}  // namespace tinygltf

namespace fcomb::render {

class MaterialTextureReader {
 public:
  MaterialTextureReader(const tinygltf::Model& model, Scene& scene) : model_(model), scene_(scene) {}
  // Throws InputError naming the material, texture or image: a texture or image index that does not exist, a
  // texture without a PNG/JPEG source, an image that could not be read or decoded, texCoord other than 0 or 1, a
  // malformed KHR_texture_transform.
  void read(const tinygltf::Material& m, const std::string& what, Material& out);

 private:
  uint32_t texture(int index, const std::string& what);
  uint32_t sampler(int index, const std::string& what);

  const tinygltf::Model& model_;
  Scene& scene_;
  std::map<int, uint32_t> textures_;
  std::map<int, uint32_t> images_;
};

}  // namespace fcomb::render
