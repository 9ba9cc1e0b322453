#include "render/accessor_floats.hpp"

#include <algorithm>
#include <cstring>
#include <initializer_list>

#include <fmt/format.h>
#include <tiny_gltf.h>

#include "render/input_error.hpp"

namespace fcomb::render {
namespace {

uint32_t components_of(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    default: return 0;
  }
}

}  // namespace

AccessorFloats read_accessor_floats(const tinygltf::Model& model, int index, const std::string& what,
                                    std::initializer_list<uint32_t> allowed_components, bool allow_normalized) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) {
    throw InputError(fmt::format("{}: accessor {} does not exist ({} accessors)", what, index, model.accessors.size()));
  }
  const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
  const std::string name = fmt::format("{}: accessor {}", what, index);
  const uint32_t components = components_of(a.type);
  if (std::find(allowed_components.begin(), allowed_components.end(), components) == allowed_components.end()) {
    throw InputError(fmt::format("{} has type {}, which this attribute does not allow", name, a.type));
  }
  std::size_t component_bytes = 0;
  if (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
    component_bytes = 4;
  } else if (allow_normalized && a.normalized && a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
    component_bytes = 1;
  } else if (allow_normalized && a.normalized && a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
    component_bytes = 2;
  } else {
    throw InputError(fmt::format("{} has componentType {}{}, which this attribute does not allow ({})", name,
                                 a.componentType, a.normalized ? " (normalized)" : "",
                                 allow_normalized ? "FLOAT or normalized UNSIGNED_BYTE/UNSIGNED_SHORT" : "FLOAT"));
  }
  if (a.sparse.isSparse) throw InputError(name + " is sparse (not supported for this attribute)");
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
    throw InputError(
        fmt::format("{}: bufferView {} runs past its buffer of {} bytes", name, a.bufferView, data.size()));
  }
  if (a.count == 0) throw InputError(name + " has count 0");
  const std::size_t element = component_bytes * components;
  const std::size_t stride = view.byteStride != 0 ? view.byteStride : element;
  // Bounded by the view's length before any product, so nothing below overflows.
  if (stride < element || a.byteOffset > view.byteLength || a.count > view.byteLength / stride + 1 ||
      a.byteOffset + stride * (a.count - 1) + element > view.byteLength) {
    throw InputError(fmt::format("{} (offset {}, {} elements, stride {}) is out of range of bufferView {} ({} bytes)",
                                 name, a.byteOffset, a.count, stride, a.bufferView, view.byteLength));
  }
  const unsigned char* first = data.data() + view.byteOffset + a.byteOffset;
  AccessorFloats out;
  out.components = components;
  out.values.resize(a.count * components);
  for (std::size_t i = 0; i < a.count; ++i) {
    const unsigned char* p = first + i * stride;
    for (uint32_t c = 0; c < components; ++c) {
      float v = 0.0f;
      if (component_bytes == 4) {
        std::memcpy(&v, p + 4 * c, 4);  // memcpy: the file gives no alignment guarantee
      } else if (component_bytes == 2) {
        uint16_t u = 0;
        std::memcpy(&u, p + 2 * c, 2);
        v = static_cast<float>(u) / 65535.0f;
      } else {
        v = static_cast<float>(p[c]) / 255.0f;
      }
      out.values[i * components + c] = v;
    }
  }
  return out;
}

}  // namespace fcomb::render
