// The mip chain of an RGBA8 or RGBA16 image, generated on the host with a 2x2 box filter (odd sizes: the last row or
// column is repeated), averaged in linear light for sRGB images, so the chain is identical on every device and needs
// no blit-capable format.
#pragma once

#include <cstdint>
#include <vector>

#include "scene/scene.hpp"

namespace fcomb::render {

struct MipChain {
  uint32_t levels = 0;
  std::vector<uint8_t> bytes;     // every level, tightly packed, level 0 first
  std::vector<uint64_t> offsets;  // byte offset of each level in `bytes`
};

// floor(log2(max(width, height))) + 1 levels, down to 1x1, of image.rgba (8 bits per channel).
MipChain make_mip_chain(const TextureImage& image, bool srgb);
// The same of image.rgba16 (linear, 16 bits per channel, `bytes` little-endian); image.rgba16 must not be empty.
MipChain make_mip_chain16(const TextureImage& image);

}  // namespace fcomb::render
