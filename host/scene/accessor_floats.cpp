#include "scene/accessor_floats.hpp"

#include <algorithm>
#include <initializer_list>

#include <fmt/format.h>
#include <tiny_gltf.h>

#include "scene/gltf_accessor.hpp"
#include "scene/input_error.hpp"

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
  const bool normalized_ok = allow_normalized && a.normalized &&
                             (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                              a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !normalized_ok) {
    throw InputError(fmt::format("{} has componentType {}{}, which this attribute does not allow ({})", name,
                                 a.componentType, a.normalized ? " (normalized)" : "",
                                 allow_normalized ? "FLOAT or normalized UNSIGNED_BYTE/UNSIGNED_SHORT" : "FLOAT"));
  }
  if (a.count == 0) throw InputError(name + " has count 0");
  // The bytes, with sparse substitution and every range checked, come from the one accessor reader.
  AccessorFloats out;
  out.components = components;
  out.values = accessor_floats(read_accessor(model, index, what));
  return out;
}

}  // namespace fcomb::render
