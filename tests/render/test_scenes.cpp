#include "test_scenes.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace fcomb::render::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

void append(std::vector<uint8_t>& bin, const void* data, std::size_t bytes) {
  const auto* p = static_cast<const uint8_t*>(data);
  bin.insert(bin.end(), p, p + bytes);
}

std::string base64(const std::vector<uint8_t>& data) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < data.size(); i += 3) {
    const uint32_t v = (uint32_t{data[i]} << 16) | (uint32_t{data[i + 1]} << 8) | data[i + 2];
    for (int k = 3; k >= 0; --k) out += table[(v >> (6 * k)) & 63];
  }
  if (i + 1 == data.size()) {
    const uint32_t v = uint32_t{data[i]} << 16;
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == data.size()) {
    const uint32_t v = (uint32_t{data[i]} << 16) | (uint32_t{data[i + 1]} << 8);
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += table[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

// Unit quaternion (x, y, z, w) turning local -Z onto `dir` (unit).
std::array<double, 4> rotation_to(const std::array<double, 3>& dir) {
  const double fx = 0.0, fy = 0.0, fz = -1.0;
  const double d = fx * dir[0] + fy * dir[1] + fz * dir[2];
  if (d < -0.999999) return {0.0, 1.0, 0.0, 0.0};  // opposite: half turn about Y
  const double cx = fy * dir[2] - fz * dir[1], cy = fz * dir[0] - fx * dir[2], cz = fx * dir[1] - fy * dir[0];
  const double w = 1.0 + d;
  const double len = std::sqrt(cx * cx + cy * cy + cz * cz + w * w);
  return {cx / len, cy / len, cz / len, w / len};
}

}  // namespace

SphereSceneDesc standard_sphere() {
  SphereSceneDesc d;
  const double l[3] = {0.5, -0.6, -0.8};  // travels down, right and away from the camera
  const double len = std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
  d.light_travel = std::array<double, 3>{l[0] / len, l[1] / len, l[2] / len};
  d.camera_distance = 4.0;
  return d;
}

GltfDoc sphere_scene(const SphereSceneDesc& desc) {
  std::vector<float> positions;
  std::vector<float> normals;
  std::vector<uint32_t> indices;
  const uint32_t S = desc.segments;
  const uint32_t R = desc.rings;
  // Rows of S+1 vertices (seam duplicated) from the north pole (k = 0) to the south pole (k = R).
  for (uint32_t k = 0; k <= R; ++k) {
    const double phi = kPi * k / R;
    for (uint32_t j = 0; j <= S; ++j) {
      const double th = 2.0 * kPi * j / S;
      const double n[3] = {std::sin(phi) * std::sin(th), std::cos(phi), std::sin(phi) * std::cos(th)};
      for (int c = 0; c < 3; ++c) {
        positions.push_back(static_cast<float>(desc.radius * n[c]));
        normals.push_back(static_cast<float>(n[c]));
      }
    }
  }
  for (uint32_t k = 0; k < R; ++k) {
    for (uint32_t j = 0; j < S; ++j) {
      const uint32_t a = k * (S + 1) + j, b = (k + 1) * (S + 1) + j, c = b + 1, d = a + 1;
      // Counter-clockwise seen from outside.
      if (k != 0) indices.insert(indices.end(), {a, b, d});
      if (k != R - 1) indices.insert(indices.end(), {d, b, c});
    }
  }
  GltfDoc doc;
  const std::size_t vcount = positions.size() / 3;
  append(doc.bin, positions.data(), positions.size() * 4);
  const std::size_t normal_offset = doc.bin.size();
  append(doc.bin, normals.data(), normals.size() * 4);
  const std::size_t index_offset = doc.bin.size();
  append(doc.bin, indices.data(), indices.size() * 4);

  using nlohmann::json;
  json j;
  j["asset"] = {{"version", "2.0"}, {"generator", "fcomb render tests"}};
  j["buffers"] = json::array({{{"byteLength", doc.bin.size()}}});
  j["bufferViews"] = json::array({
      {{"buffer", 0}, {"byteOffset", 0}, {"byteLength", positions.size() * 4}, {"target", 34962}},
      {{"buffer", 0}, {"byteOffset", normal_offset}, {"byteLength", normals.size() * 4}, {"target", 34962}},
      {{"buffer", 0}, {"byteOffset", index_offset}, {"byteLength", indices.size() * 4}, {"target", 34963}},
  });
  j["accessors"] = json::array({
      {{"bufferView", 0},
       {"componentType", 5126},
       {"count", vcount},
       {"type", "VEC3"},
       {"min", {-desc.radius, -desc.radius, -desc.radius}},
       {"max", {desc.radius, desc.radius, desc.radius}}},
      {{"bufferView", 1}, {"componentType", 5126}, {"count", vcount}, {"type", "VEC3"}},
      {{"bufferView", 2}, {"componentType", 5125}, {"count", indices.size()}, {"type", "SCALAR"}},
  });
  json attributes = {{"POSITION", 0}};
  if (desc.normals) attributes["NORMAL"] = 1;
  const std::vector<double> shininess =
      desc.row_shininess.empty() ? std::vector<double>{desc.shininess.value_or(0.0)} : desc.row_shininess;
  json materials = json::array();
  json meshes = json::array();
  json nodes = json::array();
  json scene_nodes = json::array();
  for (std::size_t i = 0; i < shininess.size(); ++i) {
    json m = {{"name", "sphere" + std::to_string(i)},
              {"pbrMetallicRoughness",
               {{"baseColorFactor", {desc.base_color[0], desc.base_color[1], desc.base_color[2], 1.0}},
                {"metallicFactor", 0.0},
                {"roughnessFactor", desc.roughness}}}};
    if (desc.shininess || !desc.row_shininess.empty()) m["extras"] = {{"fcomb", {{"shininess", shininess[i]}}}};
    materials.push_back(m);
    meshes.push_back({{"name", "sphere" + std::to_string(i)},
                      {"primitives", json::array({{{"attributes", attributes}, {"indices", 2}, {"material", i}}})}});
    const double x = (static_cast<double>(i) - 0.5 * static_cast<double>(shininess.size() - 1)) * 2.5 * desc.radius;
    json node = {{"name", "sphere" + std::to_string(i)}, {"mesh", i}};
    if (x != 0.0) node["translation"] = {x, 0.0, 0.0};
    scene_nodes.push_back(nodes.size());
    nodes.push_back(node);
  }
  j["materials"] = materials;
  j["meshes"] = meshes;
  if (desc.light_travel) {
    j["extensionsUsed"] = {"KHR_lights_punctual"};
    j["extensions"] = {{"KHR_lights_punctual",
                        {{"lights", json::array({{{"name", "key"},
                                                  {"type", "directional"},
                                                  {"color", {1.0, 1.0, 1.0}},
                                                  {"intensity", desc.light_intensity}}})}}}};
    const auto q = rotation_to(*desc.light_travel);
    scene_nodes.push_back(nodes.size());
    nodes.push_back({{"name", "key"},
                     {"rotation", {q[0], q[1], q[2], q[3]}},
                     {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  }
  if (desc.camera_distance) {
    j["cameras"] = json::array({{{"name", "cam"},
                                 {"type", "perspective"},
                                 {"perspective", {{"yfov", desc.yfov}, {"znear", 0.1}, {"zfar", 100.0}}}}});
    scene_nodes.push_back(nodes.size());
    nodes.push_back({{"name", "cam"}, {"camera", 0}, {"translation", {0.0, 0.0, *desc.camera_distance}}});
  }
  j["nodes"] = nodes;
  j["scenes"] = json::array({{{"name", "scene"}, {"nodes", scene_nodes}}});
  j["scene"] = 0;
  return doc.json = j, doc;
}

void write_gltf(const std::filesystem::path& path, const GltfDoc& doc) {
  nlohmann::json j = doc.json;
  j["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(doc.bin);
  std::ofstream out(path, std::ios::binary);
  out << j.dump(1);
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

void write_glb(const std::filesystem::path& path, const GltfDoc& doc) {
  std::string json = doc.json.dump();
  while (json.size() % 4 != 0) json += ' ';
  std::vector<uint8_t> bin = doc.bin;
  while (bin.size() % 4 != 0) bin.push_back(0);
  const uint32_t total = 12 + 8 + static_cast<uint32_t>(json.size()) + 8 + static_cast<uint32_t>(bin.size());
  std::vector<uint8_t> out;
  const uint32_t header[3] = {0x46546C67u, 2u, total};
  append(out, header, 12);
  const uint32_t json_chunk[2] = {static_cast<uint32_t>(json.size()), 0x4E4F534Au};
  append(out, json_chunk, 8);
  append(out, json.data(), json.size());
  const uint32_t bin_chunk[2] = {static_cast<uint32_t>(bin.size()), 0x004E4942u};
  append(out, bin_chunk, 8);
  append(out, bin.data(), bin.size());
  std::ofstream f(path, std::ios::binary);
  f.write(reinterpret_cast<const char*>(out.data()), static_cast<std::streamsize>(out.size()));
  if (!f) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace fcomb::render::test
