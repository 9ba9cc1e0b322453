#include "scene/mesh_validation.hpp"

#include <cmath>

#include <fmt/format.h>
#include <tiny_gltf.h>

#include "scene/gltf_accessor.hpp"
#include "scene/input_error.hpp"

namespace fcomb::render {
std::vector<glm::vec3> read_vec3_accessor(const tinygltf::Model& model, int accessor, const std::string& what) {
  if (accessor >= 0 && static_cast<std::size_t>(accessor) < model.accessors.size()) {
    const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(accessor)];
    if (a.type != TINYGLTF_TYPE_VEC3 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) {
      throw InputError(fmt::format("{}: accessor {} must be FLOAT VEC3 (type {}, componentType {})", what, accessor,
                                   a.type, a.componentType));
    }
  }
  const std::vector<float> floats = accessor_floats(read_accessor(model, accessor, what));
  std::vector<glm::vec3> out(floats.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = glm::vec3(floats[3 * i], floats[3 * i + 1], floats[3 * i + 2]);
  return out;
}

std::vector<uint32_t> read_index_accessor(const tinygltf::Model& model, int accessor, const std::string& what) {
  if (accessor < 0 || static_cast<std::size_t>(accessor) >= model.accessors.size()) {
    throw InputError(
        fmt::format("{}: index accessor {} does not exist ({} accessors)", what, accessor, model.accessors.size()));
  }
  const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(accessor)];
  const bool unsigned_type = a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                             a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                             a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  if (a.type != TINYGLTF_TYPE_SCALAR || !unsigned_type) {
    throw InputError(fmt::format("{}: index accessor {} must be an unsigned SCALAR (type {}, componentType {})", what,
                                 accessor, a.type, a.componentType));
  }
  return accessor_uints(read_accessor(model, accessor, what), what);
}

void require_finite(const std::vector<glm::vec3>& values, const std::string& what) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    const glm::vec3& v = values[i];
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
      throw InputError(fmt::format("{}: value {} is not finite ({}, {}, {})", what, i, v.x, v.y, v.z));
    }
  }
}

void require_indices_below(const std::vector<uint32_t>& indices, std::size_t vertex_count, const std::string& what) {
  for (std::size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] >= vertex_count) {
      throw InputError(
          fmt::format("{}: index {} at position {} is past the vertex count {}", what, indices[i], i, vertex_count));
    }
  }
}

bool normalize_normals(std::vector<glm::vec3>& normals) {
  for (glm::vec3& n : normals) {
    const float len = glm::length(n);
    if (!std::isfinite(len) || len < 0.5f || len > 2.0f) return false;
    n /= len;
  }
  return true;
}

}  // namespace fcomb::render
