#include "scene/gltf_materials.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <fmt/format.h>
#include <tiny_gltf.h>

#include "scene/input_error.hpp"
#include "scene/texture_decode.hpp"

namespace fcomb::render {
namespace {

constexpr const char* kTextureTransform = "KHR_texture_transform";

bool finite_number(const tinygltf::Value& v) { return v.IsNumber() && std::isfinite(v.GetNumberAsDouble()); }

glm::dvec2 pair_or(const tinygltf::Value& ext, const char* key, glm::dvec2 fallback, const std::string& what) {
  if (!ext.Has(key)) return fallback;
  const tinygltf::Value& v = ext.Get(key);
  if (!v.IsArray() || v.ArrayLen() != 2 || !finite_number(v.Get(0)) || !finite_number(v.Get(1))) {
    throw InputError(fmt::format("{}: {}.{} must be 2 finite numbers", what, kTextureTransform, key));
  }
  return {v.Get(0).GetNumberAsDouble(), v.Get(1).GetNumberAsDouble()};
}

// KHR_texture_transform: uv' = T(offset) R(rotation) S(scale) uv, with R = [[cos, sin], [-sin, cos]] (the extension's
// README, "Transformation"), and its texCoord override.
void apply_transform(const tinygltf::ExtensionMap& extensions, const std::string& what, TextureRef& ref) {
  const auto it = extensions.find(kTextureTransform);
  if (it == extensions.end()) return;
  const tinygltf::Value& ext = it->second;
  if (!ext.IsObject()) throw InputError(fmt::format("{}: {} must be an object", what, kTextureTransform));
  const glm::dvec2 offset = pair_or(ext, "offset", {0.0, 0.0}, what);
  const glm::dvec2 scale = pair_or(ext, "scale", {1.0, 1.0}, what);
  double rotation = 0.0;
  if (ext.Has("rotation")) {
    if (!finite_number(ext.Get("rotation"))) {
      throw InputError(fmt::format("{}: {}.rotation must be a finite number", what, kTextureTransform));
    }
    rotation = ext.Get("rotation").GetNumberAsDouble();
  }
  if (ext.Has("texCoord")) {
    if (!ext.Get("texCoord").IsInt()) {
      throw InputError(fmt::format("{}: {}.texCoord must be an integer", what, kTextureTransform));
    }
    const int t = ext.Get("texCoord").GetNumberAsInt();
    if (t < 0 || t > 1) {
      throw InputError(
          fmt::format("{}: {}.texCoord {} is not supported (TEXCOORD_0 and TEXCOORD_1)", what, kTextureTransform, t));
    }
    ref.texcoord = static_cast<uint32_t>(t);
  }
  const double c = std::cos(rotation);
  const double s = std::sin(rotation);
  ref.transform.row0 =
      glm::vec3(static_cast<float>(c * scale.x), static_cast<float>(s * scale.y), static_cast<float>(offset.x));
  ref.transform.row1 =
      glm::vec3(static_cast<float>(-s * scale.x), static_cast<float>(c * scale.y), static_cast<float>(offset.y));
}

}  // namespace

uint32_t MaterialTextureReader::sampler(int index, const std::string& what) {
  Sampler s;  // no sampler: repeat wrapping and auto filtering (specification, section "Samplers")
  if (index >= 0) {
    if (static_cast<std::size_t>(index) >= model_.samplers.size()) {
      throw InputError(fmt::format("{}: sampler {} does not exist ({} samplers)", what, index, model_.samplers.size()));
    }
    const tinygltf::Sampler& g = model_.samplers[static_cast<std::size_t>(index)];
    s.mag_filter = std::max(g.magFilter, 0);
    s.min_filter = std::max(g.minFilter, 0);
    s.wrap_s = g.wrapS;
    s.wrap_t = g.wrapT;
  }
  auto it = std::find(scene_.samplers.begin(), scene_.samplers.end(), s);
  if (it != scene_.samplers.end()) return static_cast<uint32_t>(it - scene_.samplers.begin());
  scene_.samplers.push_back(s);
  return static_cast<uint32_t>(scene_.samplers.size() - 1);
}

uint32_t MaterialTextureReader::texture(int index, const std::string& what) {
  if (auto it = textures_.find(index); it != textures_.end()) return it->second;
  if (index < 0 || static_cast<std::size_t>(index) >= model_.textures.size()) {
    throw InputError(fmt::format("{}: texture {} does not exist ({} textures)", what, index, model_.textures.size()));
  }
  const tinygltf::Texture& t = model_.textures[static_cast<std::size_t>(index)];
  const std::string tex = fmt::format("{}: texture {}", what, index);
  if (t.source < 0) {
    throw InputError(tex +
                     " has no PNG/JPEG source image (extension-only sources such as KTX2 or WebP are not "
                     "supported)");
  }
  if (static_cast<std::size_t>(t.source) >= model_.images.size()) {
    throw InputError(fmt::format("{}: image {} does not exist ({} images)", tex, t.source, model_.images.size()));
  }
  Texture out;
  if (auto it = images_.find(t.source); it != images_.end()) {
    out.image = it->second;
  } else {
    const tinygltf::Image& g = model_.images[static_cast<std::size_t>(t.source)];
    std::string name = fmt::format("image {}", t.source);
    if (!g.uri.empty() && g.uri.rfind("data:", 0) != 0) name += " '" + g.uri + "'";
    // The decode callback (texture_decode.hpp) filled every image it could read; an empty one is an external file
    // tinygltf could not read (missing, unreadable, or refused by the folder jail).
    if (g.image.empty() || g.component != 4 || (g.bits != 8 && g.bits != 16) ||
        g.image.size() != static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height) * 4 * (g.bits / 8)) {
      throw InputError(
          fmt::format("{}: {} could not be read (missing file, unreadable, or outside the scene's "
                      "folder)",
                      tex, name));
    }
    TextureImage img;
    img.name = name;
    img.width = static_cast<uint32_t>(g.width);
    img.height = static_cast<uint32_t>(g.height);
    if (g.bits == 16) {
      img.rgba16.resize(g.image.size() / 2);
      std::memcpy(img.rgba16.data(), g.image.data(), g.image.size());
      img.rgba = to_8_bits(img.rgba16);
    } else {
      img.rgba = g.image;
    }
    out.image = static_cast<uint32_t>(scene_.images.size());
    scene_.images.push_back(std::move(img));
    images_[t.source] = out.image;
  }
  out.sampler = sampler(t.sampler, tex);
  const auto result = static_cast<uint32_t>(scene_.textures.size());
  scene_.textures.push_back(out);
  textures_[index] = result;
  return result;
}

void MaterialTextureReader::read(const tinygltf::Material& m, const std::string& what, Material& out) {
  auto ref = [&](int index, int texcoord, const tinygltf::ExtensionMap& extensions, const char* slot,
                 double scale) -> std::optional<TextureRef> {
    if (index < 0) return std::nullopt;
    const std::string at = fmt::format("{} {}", what, slot);
    TextureRef r;
    r.texture = texture(index, at);
    if (texcoord < 0 || texcoord > 1) {
      throw InputError(fmt::format("{}: texCoord {} is not supported (TEXCOORD_0 and TEXCOORD_1)", at, texcoord));
    }
    r.texcoord = static_cast<uint32_t>(texcoord);
    if (!std::isfinite(scale)) throw InputError(at + ": scale/strength is not finite");
    r.scale = static_cast<float>(scale);
    apply_transform(extensions, at, r);
    return r;
  };
  const auto& pbr = m.pbrMetallicRoughness;
  out.alpha = static_cast<float>(std::clamp(pbr.baseColorFactor.size() == 4 ? pbr.baseColorFactor[3] : 1.0, 0.0, 1.0));
  out.base_color_texture = ref(pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
                               pbr.baseColorTexture.extensions, "baseColorTexture", 1.0);
  out.metallic_roughness_texture = ref(pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
                                       pbr.metallicRoughnessTexture.extensions, "metallicRoughnessTexture", 1.0);
  out.normal_texture = ref(m.normalTexture.index, m.normalTexture.texCoord, m.normalTexture.extensions, "normalTexture",
                           m.normalTexture.scale);
  out.occlusion_texture = ref(m.occlusionTexture.index, m.occlusionTexture.texCoord, m.occlusionTexture.extensions,
                              "occlusionTexture", std::clamp(m.occlusionTexture.strength, 0.0, 1.0));
  out.emissive_texture =
      ref(m.emissiveTexture.index, m.emissiveTexture.texCoord, m.emissiveTexture.extensions, "emissiveTexture", 1.0);
  if (!m.emissiveFactor.empty()) {
    if (m.emissiveFactor.size() != 3) throw InputError(what + ": emissiveFactor must be 3 numbers");
    for (int k = 0; k < 3; ++k) {
      const double e = m.emissiveFactor[static_cast<std::size_t>(k)];
      if (!std::isfinite(e)) throw InputError(what + ": emissiveFactor is not finite");
      out.emissive[k] = static_cast<float>(std::clamp(e, 0.0, 1.0));
    }
  }
  if (auto it = m.extensions.find("KHR_materials_emissive_strength"); it != m.extensions.end()) {
    // KHR_materials_emissive_strength: emissiveStrength (>= 0, default 1) multiplies emissiveFactor.
    const tinygltf::Value& e = it->second;
    if (!e.IsObject()) throw InputError(what + ": KHR_materials_emissive_strength must be an object");
    if (e.Has("emissiveStrength")) {
      const tinygltf::Value& v = e.Get("emissiveStrength");
      const double strength = v.IsNumber() ? v.GetNumberAsDouble() : -1.0;
      if (!(std::isfinite(strength) && strength >= 0.0 && strength <= 1e6)) {
        throw InputError(what + ": KHR_materials_emissive_strength.emissiveStrength must be a number in [0, 1e6]");
      }
      out.emissive *= static_cast<float>(strength);
    }
  }
  // KHR_materials_unlit: the material is its base colour, no lighting (an empty object).
  if (m.extensions.count("KHR_materials_unlit") > 0) out.unlit = true;
  if (m.alphaMode == "MASK") {
    out.alpha_mode = AlphaMode::mask;
  } else if (m.alphaMode == "BLEND") {
    out.alpha_mode = AlphaMode::blend;
  } else {
    out.alpha_mode = AlphaMode::opaque;
  }
  if (!std::isfinite(m.alphaCutoff) || m.alphaCutoff < 0.0) throw InputError(what + ": alphaCutoff must be >= 0");
  out.alpha_cutoff = static_cast<float>(m.alphaCutoff);
  out.double_sided = m.doubleSided;
}

}  // namespace fcomb::render
