// The textured quad scenes of test_scenes.hpp and the minimal PNG writer they embed.
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "test_scenes.hpp"

namespace fcomb::render::test {
namespace {

void append(std::vector<uint8_t>& out, const void* data, std::size_t bytes) {
  const auto* p = static_cast<const uint8_t*>(data);
  out.insert(out.end(), p, p + bytes);
}

void put_be32(std::vector<uint8_t>& out, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<uint8_t>(v >> s));
}

uint32_t crc32(const uint8_t* data, std::size_t n, uint32_t crc = 0xffffffffu) {
  for (std::size_t i = 0; i < n; ++i) {
    crc ^= data[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return crc;
}

void chunk(std::vector<uint8_t>& png, const char* type, const std::vector<uint8_t>& data) {
  put_be32(png, static_cast<uint32_t>(data.size()));
  std::vector<uint8_t> body(type, type + 4);
  body.insert(body.end(), data.begin(), data.end());
  png.insert(png.end(), body.begin(), body.end());
  put_be32(png, crc32(body.data(), body.size()) ^ 0xffffffffu);
}

std::vector<uint8_t> ihdr(uint32_t w, uint32_t h, uint8_t bits = 8) {
  std::vector<uint8_t> d;
  put_be32(d, w);
  put_be32(d, h);
  d.insert(d.end(), {bits, 6, 0, 0, 0});  // RGBA of `bits` per channel, deflate, no filter variants, no interlace
  return d;
}

const uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

std::string base64(const std::vector<uint8_t>& data) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < data.size(); i += 3) {
    const uint32_t v = (uint32_t{data[i]} << 16) | (i + 1 < data.size() ? uint32_t{data[i + 1]} << 8 : 0) |
                       (i + 2 < data.size() ? data[i + 2] : 0);
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += i + 1 < data.size() ? table[(v >> 6) & 63] : '=';
    out += i + 2 < data.size() ? table[v & 63] : '=';
  }
  return out;
}

// Scanlines (each with filter byte 0) in zlib stored blocks (at most 65535 bytes each) with the Adler-32 trailer.
std::vector<uint8_t> png_of_scanlines(uint32_t width, uint32_t height, uint8_t bits, const std::vector<uint8_t>& raw) {
  std::vector<uint8_t> z = {0x78, 0x01};
  for (std::size_t i = 0; i < raw.size() || i == 0; i += 65535) {
    const std::size_t n = std::min<std::size_t>(65535, raw.size() - i);
    z.push_back(i + n >= raw.size() ? 1 : 0);
    z.push_back(static_cast<uint8_t>(n & 0xff));
    z.push_back(static_cast<uint8_t>(n >> 8));
    z.push_back(static_cast<uint8_t>(~n & 0xff));
    z.push_back(static_cast<uint8_t>((~n >> 8) & 0xff));
    append(z, raw.data() + i, n);
    if (raw.empty()) break;
  }
  uint32_t a = 1, b = 0;
  for (uint8_t v : raw) {
    a = (a + v) % 65521;
    b = (b + a) % 65521;
  }
  put_be32(z, (b << 16) | a);
  std::vector<uint8_t> png(kSignature, kSignature + 8);
  chunk(png, "IHDR", ihdr(width, height, bits));
  chunk(png, "IDAT", z);
  chunk(png, "IEND", {});
  return png;
}

}  // namespace

TestImage TestImage::solid(uint32_t w, uint32_t h, std::array<uint8_t, 4> c) {
  TestImage img{w, h, {}};
  for (uint32_t i = 0; i < w * h; ++i) img.rgba.insert(img.rgba.end(), c.begin(), c.end());
  return img;
}

void TestImage::set(uint32_t x, uint32_t y, std::array<uint8_t, 4> c) {
  std::memcpy(&rgba[(std::size_t{y} * width + x) * 4], c.data(), 4);
}

std::vector<uint8_t> encode_png(const TestImage& image) {
  std::vector<uint8_t> raw;
  for (uint32_t y = 0; y < image.height; ++y) {
    raw.push_back(0);
    append(raw, &image.rgba[std::size_t{y} * image.width * 4], std::size_t{image.width} * 4);
  }
  return png_of_scanlines(image.width, image.height, 8, raw);
}

std::vector<uint8_t> encode_png16(uint32_t width, uint32_t height, const std::vector<uint16_t>& rgba16) {
  std::vector<uint8_t> raw;
  for (uint32_t y = 0; y < height; ++y) {
    raw.push_back(0);
    for (uint32_t i = 0; i < width * 4; ++i) {
      const uint16_t v = rgba16[std::size_t{y} * width * 4 + i];
      raw.push_back(static_cast<uint8_t>(v >> 8));  // PNG samples are big-endian
      raw.push_back(static_cast<uint8_t>(v & 0xff));
    }
  }
  return png_of_scanlines(width, height, 16, raw);
}

std::vector<uint8_t> png_header_only(uint32_t width, uint32_t height) {
  std::vector<uint8_t> png(kSignature, kSignature + 8);
  chunk(png, "IHDR", ihdr(width, height));
  chunk(png, "IDAT", {0x78, 0x01, 0x00, 0x00, 0x00});
  chunk(png, "IEND", {});
  return png;
}

QuadScene quad_scene(const QuadSceneDesc& d) {
  using nlohmann::json;
  std::vector<float> pos, nrm, uv, uv1, tan;
  std::vector<uint32_t> idx;
  const uint32_t n = std::max(d.subdivisions, 1u);
  for (uint32_t j = 0; j <= n; ++j) {
    for (uint32_t i = 0; i <= n; ++i) {
      const float u = static_cast<float>(i) / static_cast<float>(n), v = static_cast<float>(j) / static_cast<float>(n);
      pos.insert(pos.end(), {-1.0f + 2.0f * u, 1.0f - 2.0f * v, 0.0f});
      nrm.insert(nrm.end(), {0.0f, 0.0f, 1.0f});
      uv.insert(uv.end(), {u, v});
      uv1.insert(uv1.end(), {1.0f - u, v});
      tan.insert(tan.end(), {1.0f, 0.0f, 0.0f, 1.0f});
    }
  }
  for (uint32_t j = 0; j < n; ++j) {
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, e = c + 1;
      idx.insert(idx.end(), {a, c, b, b, c, e});  // counter-clockwise seen from +Z
    }
  }
  QuadScene out;
  GltfDoc& doc = out.doc;
  json views = json::array();
  auto add_view = [&](const void* data, std::size_t bytes, int target) {
    while (doc.bin.size() % 4 != 0) doc.bin.push_back(0);
    json v = {{"buffer", 0}, {"byteOffset", doc.bin.size()}, {"byteLength", bytes}};
    if (target != 0) v["target"] = target;
    append(doc.bin, data, bytes);
    views.push_back(v);
    return views.size() - 1;
  };
  const std::size_t vc = pos.size() / 3;
  json accessors = json::array({
      {{"bufferView", add_view(pos.data(), pos.size() * 4, 34962)},
       {"componentType", 5126},
       {"count", vc},
       {"type", "VEC3"},
       {"min", {-1.0, -1.0, 0.0}},
       {"max", {1.0, 1.0, 0.0}}},
      {{"bufferView", add_view(nrm.data(), nrm.size() * 4, 34962)},
       {"componentType", 5126},
       {"count", vc},
       {"type", "VEC3"}},
      {{"bufferView", add_view(uv.data(), uv.size() * 4, 34962)},
       {"componentType", 5126},
       {"count", vc},
       {"type", "VEC2"}},
      {{"bufferView", add_view(idx.data(), idx.size() * 4, 34963)},
       {"componentType", 5125},
       {"count", idx.size()},
       {"type", "SCALAR"}},
  });
  json attributes = {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}};
  if (d.tangents) {
    accessors.push_back({{"bufferView", add_view(tan.data(), tan.size() * 4, 34962)},
                         {"componentType", 5126},
                         {"count", vc},
                         {"type", "VEC4"}});
    attributes["TANGENT"] = 4;
  }
  if (d.uv1_mirrored) {
    attributes["TEXCOORD_1"] = accessors.size();
    accessors.push_back({{"bufferView", add_view(uv1.data(), uv1.size() * 4, 34962)},
                         {"componentType", 5126},
                         {"count", vc},
                         {"type", "VEC2"}});
  }
  if (d.vertex_color) {
    std::vector<uint8_t> colors;
    for (std::size_t i = 0; i < vc; ++i) colors.insert(colors.end(), d.vertex_color->begin(), d.vertex_color->end());
    attributes["COLOR_0"] = accessors.size();
    accessors.push_back({{"bufferView", add_view(colors.data(), colors.size(), 34962)},
                         {"componentType", 5121},
                         {"normalized", true},
                         {"count", vc},
                         {"type", "VEC4"}});
  }
  json images = json::array(), textures = json::array(), samplers = json::array();
  bool transform_used = false;
  auto texture = [&](const QuadTexture& t) {
    const std::vector<uint8_t> png = t.png ? *t.png : encode_png(t.image);
    json image;
    if (d.source == ImageSource::data_uri) {
      image["uri"] = "data:image/png;base64," + base64(png);
    } else if (d.source == ImageSource::external_file) {
      const std::string name = d.image_prefix + std::to_string(images.size()) + ".png";
      image["uri"] = name;
      out.files.emplace_back(name, png);
    } else {
      image["bufferView"] = add_view(png.data(), png.size(), 0);
      image["mimeType"] = "image/png";
    }
    images.push_back(image);
    samplers.push_back(
        {{"magFilter", t.mag_filter}, {"minFilter", t.min_filter}, {"wrapS", t.wrap}, {"wrapT", t.wrap}});
    textures.push_back({{"source", images.size() - 1}, {"sampler", samplers.size() - 1}});
    json info = {{"index", textures.size() - 1}};
    if (t.tex_coord != 0) info["texCoord"] = t.tex_coord;
    if (t.transform_offset || t.transform_scale || t.transform_rotation || t.transform_tex_coord) {
      json tt = json::object();
      if (t.transform_offset) tt["offset"] = {(*t.transform_offset)[0], (*t.transform_offset)[1]};
      if (t.transform_scale) tt["scale"] = {(*t.transform_scale)[0], (*t.transform_scale)[1]};
      if (t.transform_rotation) tt["rotation"] = *t.transform_rotation;
      if (t.transform_tex_coord) tt["texCoord"] = *t.transform_tex_coord;
      info["extensions"] = {{"KHR_texture_transform", tt}};
      transform_used = true;
    }
    return info;
  };
  json pbr = {{"baseColorFactor", {d.base_color[0], d.base_color[1], d.base_color[2], d.base_color[3]}},
              {"metallicFactor", d.metallic},
              {"roughnessFactor", d.roughness}};
  if (d.base_color_texture) pbr["baseColorTexture"] = texture(*d.base_color_texture);
  if (d.metallic_roughness_texture) pbr["metallicRoughnessTexture"] = texture(*d.metallic_roughness_texture);
  json material = {{"name", "quad"}, {"pbrMetallicRoughness", pbr}, {"alphaMode", d.alpha_mode}};
  if (d.alpha_mode == "MASK") material["alphaCutoff"] = d.alpha_cutoff;
  if (d.double_sided) material["doubleSided"] = true;
  if (d.emissive != std::array<double, 3>{0.0, 0.0, 0.0}) material["emissiveFactor"] = d.emissive;
  if (d.normal_texture) {
    material["normalTexture"] = texture(*d.normal_texture);
    material["normalTexture"]["scale"] = d.normal_texture->scale;
  }
  if (d.emissive_texture) material["emissiveTexture"] = texture(*d.emissive_texture);
  if (d.occlusion_texture) {
    material["occlusionTexture"] = texture(*d.occlusion_texture);
    material["occlusionTexture"]["strength"] = d.occlusion_texture->scale;
  }
  if (d.shininess) material["extras"] = {{"fcomb", {{"shininess", *d.shininess}}}};

  json j;
  j["asset"] = {{"version", "2.0"}, {"generator", "fcomb render tests"}};
  std::vector<std::string> used = {"KHR_lights_punctual"};
  if (transform_used) used.push_back("KHR_texture_transform");
  j["extensionsUsed"] = used;
  j["buffers"] = json::array({{{"byteLength", 0}}});
  j["accessors"] = accessors;
  j["materials"] = json::array({material});
  j["meshes"] =
      json::array({{{"name", "quad"},
                    {"primitives", json::array({{{"attributes", attributes}, {"indices", 3}, {"material", 0}}})}}});
  if (!images.empty()) {
    j["images"] = images;
    j["samplers"] = samplers;
    j["textures"] = textures;
  }
  j["extensions"] = {{"KHR_lights_punctual",
                      {{"lights", json::array({{{"type", "directional"}, {"intensity", 3.14159265358979323846}}})}}}};
  const double z = d.camera_behind ? -3.0 : 3.0;
  j["cameras"] =
      json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}, {"zfar", 100.0}}}}});
  json camera = {{"camera", 0}, {"translation", {0.0, 0.0, z}}};
  if (d.camera_behind) camera["rotation"] = {0.0, 1.0, 0.0, 0.0};  // half turn about Y: looks along +Z
  // The light node: identity rotation, so the light travels along -Z (onto the front face).
  // Light node: rotating -Z about X by -elevation makes it travel down and onto the quad's front.
  const double half = -0.5 * d.light_elevation_deg * 3.14159265358979323846 / 180.0;
  json light = {{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}};
  if (d.light_behind) {
    // A half turn about Y after the tilt: (0, 1, 0, 0) * (sin h, 0, 0, cos h) = (0, cos h, -sin h, 0).
    light["rotation"] = {0.0, std::cos(half), -std::sin(half), 0.0};
  } else if (d.light_elevation_deg != 0.0) {
    light["rotation"] = {std::sin(half), 0.0, 0.0, std::cos(half)};
  }
  j["nodes"] = json::array({{{"mesh", 0}}, camera, light});
  j["scenes"] = json::array({{{"nodes", {0, 1, 2}}}});
  j["scene"] = 0;
  j["bufferViews"] = views;
  j["buffers"][0]["byteLength"] = doc.bin.size();
  doc.json = j;
  return out;
}

void write_quad_scene(const std::filesystem::path& path, const QuadScene& scene) {
  write_gltf(path, scene.doc);
  for (const auto& [name, bytes] : scene.files) {
    std::ofstream f(path.parent_path() / name, std::ios::binary);
    f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!f) throw std::runtime_error("cannot write " + name);
  }
}

}  // namespace fcomb::render::test
