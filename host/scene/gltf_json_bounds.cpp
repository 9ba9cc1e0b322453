#include "scene/gltf_json_bounds.hpp"

#include <algorithm>
#include <cstring>

#include <fmt/format.h>

#include "scene/input_error.hpp"

namespace fcomb::render {

JsonShape json_shape(std::string_view text, int depth_limit, std::uint64_t value_limit) {
  JsonShape shape;
  shape.values = 1;  // the root; every other value is an array item or object member, counted where it starts
  int depth = 0;
  bool in_string = false;
  bool opened = false;  // just after '[' or '{': the next token, unless it closes, is the container's first item
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;  // the escaped character, a quote or backslash included, cannot end the string
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
    if (opened && c != ']' && c != '}') ++shape.values;
    opened = false;
    if (c == '"') {
      in_string = true;
    } else if (c == ',') {
      ++shape.values;  // one more item or member
    } else if (c == '[' || c == '{') {
      opened = true;
      shape.depth = std::max(shape.depth, ++depth);
      if (shape.depth > depth_limit) break;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
    if (shape.values > value_limit) break;
  }
  return shape;
}

std::string_view glb_json_chunk(const unsigned char* bytes, std::size_t size, std::string_view what) {
  // Binary glTF layout (glTF 2.0 specification, section 4.4): 12-byte header (magic, version, length), then the
  // JSON chunk: uint32 length, uint32 type 0x4E4F534A ("JSON"), the text.
  if (size < 20) {
    throw InputError(fmt::format("malformed glTF {}: .glb of {} bytes is shorter than its 20-byte header", what, size));
  }
  std::uint32_t length = 0;
  std::uint32_t type = 0;
  std::memcpy(&length, bytes + 12, 4);
  std::memcpy(&type, bytes + 16, 4);
  if (type != 0x4E4F534Au) {
    throw InputError(fmt::format("malformed glTF {}: .glb first chunk has type 0x{:08X}, not JSON", what, type));
  }
  if (length == 0 || length > size - 20) {
    throw InputError(
        fmt::format("malformed glTF {}: .glb JSON chunk length {} does not fit the {}-byte file", what, length, size));
  }
  return {reinterpret_cast<const char*>(bytes + 20), length};
}

void check_json_size(std::uint64_t bytes, std::string_view what) {
  if (bytes > kMaxJsonBytes) {
    throw InputError(
        fmt::format("malformed glTF {}: JSON text of {} bytes is over fcomb's limit of {} MiB (put large "
                    "buffers in a .glb or an external .bin)",
                    what, bytes, kMaxJsonBytes >> 20));
  }
}

void check_json_bounds(std::string_view text, std::string_view what) {
  check_json_size(text.size(), what);
  const JsonShape shape = json_shape(text);
  if (shape.depth > kMaxJsonDepth) {
    throw InputError(fmt::format("malformed glTF {}: JSON nests arrays and objects deeper than fcomb's limit of {}",
                                 what, kMaxJsonDepth));
  }
  if (shape.values > kMaxJsonValues) {
    throw InputError(
        fmt::format("malformed glTF {}: JSON holds more than fcomb's limit of {} values", what, kMaxJsonValues));
  }
}

}  // namespace fcomb::render
