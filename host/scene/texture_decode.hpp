// Decoding glTF images (PNG and JPEG, the two the glTF 2.0 core allows: specification, section "Images") with
// OpenImageIO from the bytes tinygltf hands over (an external file read through the scene's folder jail, a data URI
// or a bufferView), with size limits checked on the header before any pixel is decoded.
#pragma once

#include <cstdint>
#include <string>

#include "scene/scene.hpp"

namespace tinygltf {
class Model;
struct Image;
}  // namespace tinygltf

namespace fcomb::render {

inline constexpr uint32_t kMaxTextureSide = 16384;  // per side, as the render target limit
// All images of a scene together (512 MiB of decoded RGBA8); a 16-bit image counts 3 times (its RGBA16 and RGBA8
// copies). What a render really holds at its peak is about 15 bytes per budget pixel (the decoded pixels, then the
// staging buffer and lavapipe's image, each with its mip chain): 2.1 GB resident at the full budget, measured;
// docs/rendering.md states it and ctest texture_memory holds it.
inline constexpr uint64_t kMaxTexturePixels = uint64_t{1} << 27;

// The container checked before any pixel is decoded (throws InputError "<name>: <why>"): a PNG's chunks or a JPEG's
// markers cover the bytes exactly (truncated files and trailing data are refused), JPEG is Huffman-coded, and the
// compressed data is large enough for the dimensions the header claims.
void check_image_structure(const unsigned char* bytes, std::size_t size, const std::string& name);

// Throws InputError "<name>: <why>" for bytes that are not a PNG or JPEG, a header over the limits, a decode failure,
// or more than `budget` pixels. Pixels come out as RGBA8 (grey replicated, alpha 255 when absent), unassociated
// alpha, rows top to bottom; a 16-bit PNG also as RGBA16 in `rgba16`, with `rgba` its rounding to 8 bits.
TextureImage decode_image_bytes(const unsigned char* bytes, std::size_t size, const std::string& name,
                                uint64_t& budget);

// What tinygltf's image callback needs: the model being loaded (to check a bufferView image's range before its bytes
// are read) and the pixel budget left.
struct ImageDecodeContext {
  const tinygltf::Model* model = nullptr;
  uint64_t budget = kMaxTexturePixels;
};

// The 8-bit rounding of 16-bit channels: round(v * 255 / 65535).
std::vector<uint8_t> to_8_bits(const std::vector<uint16_t>& v);

// tinygltf's LoadImageDataFunction: decodes into image->image (RGBA8, or RGBA16 little-endian with bits = 16 for a
// 16-bit PNG) or fails with a one-line err naming the image.
bool decode_gltf_image(tinygltf::Image* image, int index, std::string* err, std::string* warn, int req_width,
                       int req_height, const unsigned char* bytes, int size, void* context);

}  // namespace fcomb::render
