#include "scene/gltf_attributes.hpp"

#include <cmath>

#include <fmt/format.h>
#include <tiny_gltf.h>

#include "scene/accessor_floats.hpp"
#include "scene/input_error.hpp"

namespace fcomb::render {
namespace {

const int* find_attribute(const tinygltf::Primitive& p, const char* name) {
  const auto it = p.attributes.find(name);
  return it == p.attributes.end() ? nullptr : &it->second;
}

AccessorFloats read_matching(const tinygltf::Model& model, int accessor, const MeshPrimitive& out, const char* name,
                             std::initializer_list<uint32_t> components, bool normalized) {
  const std::string what = out.name + " " + name;
  AccessorFloats f = read_accessor_floats(model, accessor, what, components, normalized);
  if (f.count() != out.positions.size()) {
    throw InputError(fmt::format("{}: {} elements, POSITION {}", what, f.count(), out.positions.size()));
  }
  for (std::size_t i = 0; i < f.values.size(); ++i) {
    if (!std::isfinite(f.values[i]))
      throw InputError(fmt::format("{}: value {} is not finite", what, i / f.components));
  }
  return f;
}

}  // namespace

void read_optional_attributes(const tinygltf::Model& model, const tinygltf::Primitive& primitive, MeshPrimitive& out,
                              std::vector<std::string>& warnings) {
  for (int set = 0; set < 2; ++set) {
    const char* name = set == 0 ? "TEXCOORD_0" : "TEXCOORD_1";
    if (const int* a = find_attribute(primitive, name)) {
      const AccessorFloats f = read_matching(model, *a, out, name, {2}, true);
      auto& uv = out.texcoords[set];
      uv.resize(f.count());
      for (std::size_t i = 0; i < uv.size(); ++i) uv[i] = {f.values[2 * i], f.values[2 * i + 1]};
    }
  }
  if (const int* a = find_attribute(primitive, "COLOR_0")) {
    const AccessorFloats f = read_matching(model, *a, out, "COLOR_0", {3, 4}, true);
    out.colors.resize(f.count());
    for (std::size_t i = 0; i < out.colors.size(); ++i) {
      const float* v = &f.values[i * f.components];
      out.colors[i] = {v[0], v[1], v[2], f.components == 4 ? v[3] : 1.0f};
    }
  }
  if (const int* a = find_attribute(primitive, "TANGENT")) {
    const AccessorFloats f = read_matching(model, *a, out, "TANGENT", {4}, false);
    out.tangents.resize(f.count());
    for (std::size_t i = 0; i < out.tangents.size(); ++i) {
      const glm::vec4 t(f.values[4 * i], f.values[4 * i + 1], f.values[4 * i + 2], f.values[4 * i + 3]);
      const float len = glm::length(glm::vec3(t));
      if (!(len > 1e-6f) || std::abs(std::abs(t.w) - 1.0f) > 1e-3f) {
        warnings.push_back(
            fmt::format("{} TANGENT {} has a zero direction or a w other than +-1: TANGENT dropped, "
                        "the normal map's frame comes from derivatives",
                        out.name, i));
        out.tangents.clear();
        break;
      }
      out.tangents[i] = glm::vec4(glm::vec3(t) / len, t.w > 0.0f ? 1.0f : -1.0f);
    }
  }
}

}  // namespace fcomb::render
