// Reading any glTF accessor without trusting the file, with sparse substitution applied (glTF 2.0 spec §3.6.2.3):
// the base elements come from the accessor's bufferView, or are all zeros when it has none; then the sparse
// values replace the elements at the sparse indices. Every index, offset, stride and count is checked against the
// buffers before a byte is read; every problem throws InputError with a one-line message naming the accessor.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace fcomb::render {

// An accessor without a bufferView is allocated here (zeros); this bounds what a few bytes of JSON can ask for.
// 2^20: a 1 KB file with a 15-million-element zero POSITION (2^24 allowed it) kept the sanitizer build's loader
// busy past the fuzzer's 10 s timeout (ctest fuzz_bounded); real assets use such accessors as sparse bases of a
// mesh's vertex count.
inline constexpr std::size_t kMaxZeroAccessorElements = std::size_t{1} << 20;

// An accessor's elements, tightly packed (no stride, no matrix column padding), components little-endian as in
// the file.
struct AccessorValues {
  int component_type = 0;      // TINYGLTF_COMPONENT_TYPE_*
  std::size_t components = 0;  // per element: 1 (SCALAR) to 16 (MAT4)
  std::size_t count = 0;       // elements
  bool normalized = false;
  std::vector<unsigned char> bytes;  // count * components * component_size()
  std::size_t component_size() const;
};

// Reads accessor `index` of `model` (base, zeros or sparse) and checks the sparse part as the spec requires:
// sparse.count <= count, indices of an unsigned type, strictly increasing and < count, index and value ranges
// inside bufferViews without byteStride. `what` names the use in messages ("mesh 0 primitive 0 POSITION").
AccessorValues read_accessor(const tinygltf::Model& model, int index, const std::string& what);

// Every component as a float: FLOAT as stored; normalized integers mapped as the spec's §3.11 table has it
// (c / 255 for UNSIGNED_BYTE, max(c / 127, -1) for BYTE, likewise for 16 bits); other integers converted.
std::vector<float> accessor_floats(const AccessorValues& values);
// Every component of an UNSIGNED_BYTE / UNSIGNED_SHORT / UNSIGNED_INT accessor widened to 32 bits; throws
// InputError naming `what` for any other component type.
std::vector<uint32_t> accessor_uints(const AccessorValues& values, const std::string& what);

}  // namespace fcomb::render
