// Reading a glTF vertex attribute accessor as floats, for the optional attributes (TEXCOORD_n, COLOR_0, TANGENT):
// FLOAT, or normalized UNSIGNED_BYTE / UNSIGNED_SHORT mapped to [0, 1] as c / 255 and c / 65535 (glTF 2.0
// specification, the attribute table of section "Meshes" and the normalized-integer rule of "Animations"). The
// bytes come from read_accessor (gltf_accessor.hpp): sparse applied, zeros without a bufferView, every range
// checked; throws InputError naming the accessor.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace fcomb::render {

struct AccessorFloats {
  uint32_t components = 0;    // per element: 1..4
  std::vector<float> values;  // count * components
  std::size_t count() const { return components == 0 ? 0 : values.size() / components; }
};

// `allowed_components`: e.g. {2} for TEXCOORD, {3, 4} for COLOR_0. `allow_normalized`: accept the normalized
// unsigned integer types (TEXCOORD, COLOR_0); otherwise only FLOAT (TANGENT).
AccessorFloats read_accessor_floats(const tinygltf::Model& model, int accessor, const std::string& what,
                                    std::initializer_list<uint32_t> allowed_components, bool allow_normalized);

}  // namespace fcomb::render
