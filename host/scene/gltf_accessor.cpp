#include "scene/gltf_accessor.hpp"

#include <algorithm>
#include <cstring>

#include <fmt/format.h>
#include <tiny_gltf.h>

#include "scene/input_error.hpp"

namespace fcomb::render {
namespace {

std::size_t component_size_of(int component_type) {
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

std::size_t component_count_of(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4:
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
  }
}

// Matrix columns start on 4-byte boundaries in a buffer (spec §3.6.2.4, data alignment), so a MAT2 of bytes or a
// MAT3 of bytes or shorts is stored with padding after each column.
struct ElementLayout {
  std::size_t columns = 1;
  std::size_t column_bytes = 0;  // meaningful bytes per column
  std::size_t column_stride = 0;
  std::size_t stored() const { return columns * column_stride; }
  std::size_t packed() const { return columns * column_bytes; }
};

ElementLayout layout_of(int type, std::size_t components, std::size_t component_size) {
  const std::size_t rows = type == TINYGLTF_TYPE_MAT2   ? 2
                           : type == TINYGLTF_TYPE_MAT3 ? 3
                           : type == TINYGLTF_TYPE_MAT4 ? 4
                                                        : 0;
  if (rows == 0) return {1, components * component_size, components * component_size};
  const std::size_t column = rows * component_size;
  return {rows, column, (column + 3) / 4 * 4};
}

void copy_element(const unsigned char* from, unsigned char* to, const ElementLayout& layout) {
  for (std::size_t c = 0; c < layout.columns; ++c) {
    std::memcpy(to + c * layout.column_bytes, from + c * layout.column_stride, layout.column_bytes);
  }
}

// A bufferView's bytes, with the view and its buffer checked to exist and the view to lie inside the buffer.
struct ViewBytes {
  const unsigned char* data = nullptr;
  std::size_t length = 0;
  const tinygltf::BufferView* view = nullptr;
};

ViewBytes view_bytes(const tinygltf::Model& model, int index, const std::string& name) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.bufferViews.size()) {
    throw InputError(fmt::format("{} has no valid bufferView ({} of {})", name, index, model.bufferViews.size()));
  }
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(index)];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size()) {
    throw InputError(fmt::format("{}: bufferView {} names buffer {}, which does not exist", name, index, view.buffer));
  }
  const std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
  if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset) {
    throw InputError(fmt::format("{}: bufferView {} (offset {}, length {}) runs past its buffer of {} bytes", name,
                                 index, view.byteOffset, view.byteLength, data.size()));
  }
  return {data.data() + view.byteOffset, view.byteLength, &view};
}

// The first of `count` elements of `element` bytes, `stride` apart, from `offset` into the view; checked to fit.
// The count is bounded by the view's length before any product, so nothing below overflows.
const unsigned char* element_range(const ViewBytes& v, int view_index, std::size_t offset, std::size_t count,
                                   std::size_t stride, std::size_t element, const std::string& name) {
  if (offset > v.length || count > v.length / stride + 1 || offset + stride * (count - 1) + element > v.length) {
    throw InputError(fmt::format("{} (offset {}, {} elements, stride {}) is out of range of bufferView {} ({} bytes)",
                                 name, offset, count, stride, view_index, v.length));
  }
  return v.data + offset;
}

// Sparse substitution (§3.6.2.3) into `out`, whose base elements are already in place.
void apply_sparse(const tinygltf::Model& model, const tinygltf::Accessor& a, const ElementLayout& layout,
                  const std::string& name, AccessorValues& out) {
  const auto& s = a.sparse;
  if (s.count < 1 || static_cast<std::size_t>(s.count) > a.count) {
    throw InputError(fmt::format("{}: sparse.count {} is outside [1, count {}]", name, s.count, a.count));
  }
  const auto n = static_cast<std::size_t>(s.count);
  const std::string iname = name + " sparse indices";
  const std::size_t isize = s.indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 1
                            : s.indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                            : s.indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT   ? 4
                                                                                                : 0;
  if (isize == 0) {
    throw InputError(fmt::format("{}: componentType {} is not UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT", iname,
                                 s.indices.componentType));
  }
  // "The referenced buffer view MUST NOT have its target or byteStride properties defined" (accessor.sparse.*).
  const auto packed_view = [&](int index, const std::string& what) {
    const ViewBytes v = view_bytes(model, index, what);
    if (v.view->byteStride != 0 || v.view->target != 0) {
      throw InputError(
          fmt::format("{}: bufferView {} defines byteStride or target (sparse data must not)", what, index));
    }
    return v;
  };
  if (s.indices.byteOffset < 0 || s.values.byteOffset < 0) throw InputError(name + ": sparse byteOffset is negative");
  const ViewBytes iview = packed_view(s.indices.bufferView, iname);
  const unsigned char* ip = element_range(iview, s.indices.bufferView, static_cast<std::size_t>(s.indices.byteOffset),
                                          n, isize, isize, iname);
  const std::string vname = name + " sparse values";
  const ViewBytes vview = packed_view(s.values.bufferView, vname);
  const unsigned char* vp = element_range(vview, s.values.bufferView, static_cast<std::size_t>(s.values.byteOffset), n,
                                          layout.stored(), layout.stored(), vname);
  const std::size_t packed = layout.packed();
  uint64_t previous = 0;
  for (std::size_t k = 0; k < n; ++k) {
    uint32_t index = 0;
    if (isize == 1) {
      index = ip[k];
    } else if (isize == 2) {
      uint16_t v = 0;
      std::memcpy(&v, ip + 2 * k, 2);
      index = v;
    } else {
      std::memcpy(&index, ip + 4 * k, 4);
    }
    if (index >= a.count) {
      throw InputError(
          fmt::format("{}: index {} (entry {}) is not below the accessor's count {}", iname, index, k, a.count));
    }
    if (k > 0 && index <= previous) {
      throw InputError(
          fmt::format("{}: entry {} is {}, after {} (they must strictly increase)", iname, k, index, previous));
    }
    previous = index;
    copy_element(vp + k * layout.stored(), out.bytes.data() + index * packed, layout);
  }
}

}  // namespace

std::size_t AccessorValues::component_size() const { return component_size_of(component_type); }

AccessorValues read_accessor(const tinygltf::Model& model, int index, const std::string& what) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) {
    throw InputError(fmt::format("{}: accessor {} does not exist ({} accessors)", what, index, model.accessors.size()));
  }
  const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
  const std::string name = fmt::format("{}: accessor {}", what, index);
  AccessorValues out;
  out.component_type = a.componentType;
  out.components = component_count_of(a.type);
  out.count = a.count;
  out.normalized = a.normalized;
  const std::size_t csize = component_size_of(a.componentType);
  if (csize == 0 || out.components == 0) {
    throw InputError(fmt::format("{} has an invalid componentType {} or type {}", name, a.componentType, a.type));
  }
  if (a.count == 0) throw InputError(name + " has count 0");
  const ElementLayout layout = layout_of(a.type, out.components, csize);
  if (a.bufferView < 0) {
    // No bufferView: every element is zero (§3.6.2.3), usually the base of a sparse accessor.
    if (a.count > kMaxZeroAccessorElements) {
      throw InputError(
          fmt::format("{} has no bufferView and {} elements (fcomb's limit for zero-filled accessors is {})", name,
                      a.count, kMaxZeroAccessorElements));
    }
    out.bytes.assign(a.count * layout.packed(), 0);
  } else {
    const ViewBytes view = view_bytes(model, a.bufferView, name);
    const std::size_t stride = view.view->byteStride != 0 ? view.view->byteStride : layout.stored();
    if (stride < layout.stored()) {
      throw InputError(
          fmt::format("{}: byteStride {} is smaller than the element ({} bytes)", name, stride, layout.stored()));
    }
    const unsigned char* first =
        element_range(view, a.bufferView, a.byteOffset, a.count, stride, layout.stored(), name);
    out.bytes.resize(a.count * layout.packed());  // bounded by the view's length, checked above
    for (std::size_t i = 0; i < a.count; ++i)
      copy_element(first + i * stride, out.bytes.data() + i * layout.packed(), layout);
  }
  if (a.sparse.isSparse) apply_sparse(model, a, layout, name, out);
  return out;
}

std::vector<float> accessor_floats(const AccessorValues& values) {
  const std::size_t n = values.count * values.components;
  std::vector<float> out(n);
  const unsigned char* p = values.bytes.data();
  const auto load = [&](auto sample, std::size_t i) {
    std::memcpy(&sample, p + i * sizeof(sample), sizeof(sample));  // memcpy: no alignment guarantee
    return sample;
  };
  for (std::size_t i = 0; i < n; ++i) {
    double v = 0.0;
    double scale = 0.0;  // the normalized divisor (§3.11), 0 when not normalized
    switch (values.component_type) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: out[i] = load(float{}, i); continue;
      case TINYGLTF_COMPONENT_TYPE_BYTE: v = load(int8_t{}, i), scale = 127.0; break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: v = load(uint8_t{}, i), scale = 255.0; break;
      case TINYGLTF_COMPONENT_TYPE_SHORT: v = load(int16_t{}, i), scale = 32767.0; break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: v = load(uint16_t{}, i), scale = 65535.0; break;
      case TINYGLTF_COMPONENT_TYPE_INT: v = load(int32_t{}, i), scale = 2147483647.0; break;
      default: v = load(uint32_t{}, i), scale = 4294967295.0; break;
    }
    out[i] = static_cast<float>(values.normalized ? std::max(v / scale, -1.0) : v);
  }
  return out;
}

std::vector<uint32_t> accessor_uints(const AccessorValues& values, const std::string& what) {
  const std::size_t size = values.component_size();
  const bool unsigned_type = values.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                             values.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                             values.component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  if (!unsigned_type)
    throw InputError(fmt::format("{}: componentType {} is not unsigned", what, values.component_type));
  std::vector<uint32_t> out(values.count * values.components);
  const unsigned char* p = values.bytes.data();
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (size == 1) {
      out[i] = p[i];
    } else if (size == 2) {
      uint16_t v = 0;
      std::memcpy(&v, p + 2 * i, 2);
      out[i] = v;
    } else {
      std::memcpy(&out[i], p + 4 * i, 4);
    }
  }
  return out;
}

}  // namespace fcomb::render
