// Bounds on a glTF file's JSON text, checked before anything parses it. tinygltf turns every free-form value
// (extras, extensions) into a tinygltf::Value recursively, so a file of 20 000 nested arrays overflowed the stack
// (a segmentation fault, not exit 2). The nesting depth and the number of values are counted on the raw text,
// which needs no recursion and no memory.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace fcomb::render {

// A real glTF nests about 8 deep (root, nodes, node, extensions, extension, ...); 64 leaves extras ample room.
inline constexpr int kMaxJsonDepth = 64;
// 64 MiB of JSON text: embedded (base64) buffers are long strings and cheap to hold; larger ones belong in a .glb
// BIN chunk or an external .bin file.
inline constexpr std::uint64_t kMaxJsonBytes = std::uint64_t{64} << 20;
// Parsed, each value costs about 210 bytes (the checker's nlohmann copy, tinygltf's, and its tinygltf::Value for
// extras; measured: 4 Mi numbers in extras, 0.9 GB resident). 4 million keeps the worst case under 1 GB, far from
// the CLI tests' 4 GiB address-space bound, and is several times what a 100 000-node scene needs.
inline constexpr std::uint64_t kMaxJsonValues = 4'000'000;

struct JsonShape {
  int depth = 0;             // deepest nesting of arrays and objects
  std::uint64_t values = 0;  // the root, every array item and every object member's value (keys not counted)
};

// The shape of JSON text, counted outside strings (honouring backslash escapes). Stops as soon as the depth passes
// `depth_limit` or the count passes `value_limit`. Unbalanced or invalid text is left to the parser to report.
JsonShape json_shape(std::string_view text, int depth_limit = kMaxJsonDepth,
                     std::uint64_t value_limit = kMaxJsonValues);

// The JSON chunk of a .glb held in memory (header and chunk length checked against `size`). Throws InputError
// ("malformed glTF <what>: ...") for a header too short, a first chunk that is not JSON, or one past the end.
std::string_view glb_json_chunk(const unsigned char* bytes, std::size_t size, std::string_view what);

// Throws InputError naming `what` when JSON text of `bytes` bytes is over kMaxJsonBytes (checked before reading).
void check_json_size(std::uint64_t bytes, std::string_view what);

// check_json_size, and throws InputError naming `what` when `text` nests deeper than kMaxJsonDepth or holds more
// than kMaxJsonValues values.
void check_json_bounds(std::string_view text, std::string_view what);

}  // namespace fcomb::render
