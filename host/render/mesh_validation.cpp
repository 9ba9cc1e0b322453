#include "render/mesh_validation.hpp"

#include <cmath>
#include <cstring>

#include <fmt/format.h>
#include <tiny_gltf.h>

#include "render/input_error.hpp"

namespace fcomb::render {
namespace {

struct AccessorBytes {
  const unsigned char* first = nullptr;  // element 0
  std::size_t stride = 0;
  std::size_t count = 0;
};

std::size_t component_size(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

std::size_t component_count(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
  }
}

// The byte range of an accessor, with every reference and size checked. 64-bit arithmetic with the counts
// bounded by the buffer size first, so no product below can overflow.
AccessorBytes locate(const tinygltf::Model& model, int index, const std::string& what, std::size_t element_size) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) {
    throw InputError(fmt::format("{}: accessor {} does not exist ({} accessors)", what, index, model.accessors.size()));
  }
  const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
  const std::string name = fmt::format("{}: accessor {}", what, index);
  if (a.sparse.isSparse) throw InputError(name + " is sparse (not supported)");
  if (a.bufferView < 0 || static_cast<std::size_t>(a.bufferView) >= model.bufferViews.size()) {
    throw InputError(fmt::format("{} has no valid bufferView ({})", name, a.bufferView));
  }
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(a.bufferView)];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size()) {
    throw InputError(
        fmt::format("{}: bufferView {} names buffer {}, which does not exist", name, a.bufferView, view.buffer));
  }
  const std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
  if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset) {
    throw InputError(fmt::format("{}: bufferView {} (offset {}, length {}) runs past its buffer of {} bytes", name,
                                 a.bufferView, view.byteOffset, view.byteLength, data.size()));
  }
  if (a.count == 0) throw InputError(name + " has count 0");
  const std::size_t stride = view.byteStride != 0 ? view.byteStride : element_size;
  if (stride < element_size) {
    throw InputError(
        fmt::format("{}: byteStride {} is smaller than the element ({} bytes)", name, stride, element_size));
  }
  if (a.byteOffset > view.byteLength || a.count > view.byteLength / stride + 1) {
    throw InputError(fmt::format("{} (offset {}, {} elements) is out of range of bufferView {} ({} bytes)", name,
                                 a.byteOffset, a.count, a.bufferView, view.byteLength));
  }
  const std::size_t end = a.byteOffset + stride * (a.count - 1) + element_size;
  if (end > view.byteLength) {
    throw InputError(fmt::format("{} (offset {}, {} elements, stride {}) is out of range of bufferView {} ({} bytes)",
                                 name, a.byteOffset, a.count, stride, a.bufferView, view.byteLength));
  }
  return {data.data() + view.byteOffset + a.byteOffset, stride, a.count};
}

}  // namespace

std::vector<glm::vec3> read_vec3_accessor(const tinygltf::Model& model, int accessor, const std::string& what) {
  if (accessor >= 0 && static_cast<std::size_t>(accessor) < model.accessors.size()) {
    const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(accessor)];
    if (a.type != TINYGLTF_TYPE_VEC3 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) {
      throw InputError(fmt::format("{}: accessor {} must be FLOAT VEC3 (type {}, componentType {})", what, accessor,
                                   a.type, a.componentType));
    }
  }
  const AccessorBytes bytes = locate(model, accessor, what, 12);
  std::vector<glm::vec3> out(bytes.count);
  for (std::size_t i = 0; i < bytes.count; ++i) {
    std::memcpy(&out[i], bytes.first + i * bytes.stride, 12);  // memcpy: the file gives no alignment guarantee
  }
  return out;
}

std::vector<uint32_t> read_index_accessor(const tinygltf::Model& model, int accessor, const std::string& what) {
  if (accessor < 0 || static_cast<std::size_t>(accessor) >= model.accessors.size()) {
    throw InputError(
        fmt::format("{}: index accessor {} does not exist ({} accessors)", what, accessor, model.accessors.size()));
  }
  const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(accessor)];
  const std::size_t size = component_size(a.componentType);
  const bool unsigned_type = a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                             a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                             a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  if (a.type != TINYGLTF_TYPE_SCALAR || !unsigned_type || component_count(a.type) != 1) {
    throw InputError(fmt::format("{}: index accessor {} must be an unsigned SCALAR (type {}, componentType {})", what,
                                 accessor, a.type, a.componentType));
  }
  const AccessorBytes bytes = locate(model, accessor, what, size);
  std::vector<uint32_t> out(bytes.count);
  for (std::size_t i = 0; i < bytes.count; ++i) {
    const unsigned char* p = bytes.first + i * bytes.stride;
    if (size == 1) {
      out[i] = p[0];
    } else if (size == 2) {
      uint16_t v = 0;
      std::memcpy(&v, p, 2);
      out[i] = v;
    } else {
      std::memcpy(&out[i], p, 4);
    }
  }
  return out;
}

void require_finite(const std::vector<glm::vec3>& values, const std::string& what) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    const glm::vec3& v = values[i];
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
      throw InputError(fmt::format("{}: value {} is not finite ({}, {}, {})", what, i, v.x, v.y, v.z));
    }
  }
}

void require_triangle_indices(const std::vector<uint32_t>& indices, std::size_t vertex_count, const std::string& what) {
  if (indices.empty() || indices.size() % 3 != 0) {
    throw InputError(fmt::format("{}: {} indices is not a positive multiple of 3", what, indices.size()));
  }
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
