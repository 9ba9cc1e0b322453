#include "scene/texture_mips.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

namespace fcomb::render {
namespace {

// sRGB byte -> linear, once per byte value.
const std::array<float, 256>& srgb_to_linear_table() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) {
      const double c = i / 255.0;
      t[static_cast<std::size_t>(i)] =
          static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
    }
    return t;
  }();
  return table;
}

uint8_t linear_to_srgb_byte(float v) {
  const double c = std::clamp(static_cast<double>(v), 0.0, 1.0);
  const double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  return static_cast<uint8_t>(std::lround(s * 255.0));
}

// Each level from the one before: the 2x2 box mean of `decode`d texels, stored by `encode`. T is the texel
// channel's type; `bytes` holds the levels as T, tightly packed.
template <typename T, typename Decode, typename Encode>
MipChain box_chain(uint32_t w, uint32_t h, const std::vector<T>& level0, Decode decode, Encode encode) {
  MipChain chain;
  chain.levels = 1;
  while (std::max(w >> (chain.levels - 1), h >> (chain.levels - 1)) > 1) ++chain.levels;
  std::vector<T> texels = level0;
  std::vector<uint64_t> first{0};  // in texel channels
  for (uint32_t level = 1; level < chain.levels; ++level) {
    const uint32_t pw = w;
    const uint32_t ph = h;
    w = std::max(w / 2, 1u);
    h = std::max(h / 2, 1u);
    const uint64_t parent = first.back();
    const uint64_t offset = texels.size();
    first.push_back(offset);
    texels.resize(offset + uint64_t{w} * h * 4);
    for (uint32_t y = 0; y < h; ++y) {
      for (uint32_t x = 0; x < w; ++x) {
        const uint32_t xs[2] = {std::min(2 * x, pw - 1), std::min(2 * x + 1, pw - 1)};
        const uint32_t ys[2] = {std::min(2 * y, ph - 1), std::min(2 * y + 1, ph - 1)};
        for (uint32_t c = 0; c < 4; ++c) {
          float sum = 0.0f;
          for (uint32_t sy : ys) {
            for (uint32_t sx : xs) sum += decode(texels[parent + (uint64_t{sy} * pw + sx) * 4 + c], c);
          }
          texels[offset + (uint64_t{y} * w + x) * 4 + c] = encode(sum * 0.25f, c);
        }
      }
    }
  }
  for (uint64_t f : first) chain.offsets.push_back(f * sizeof(T));
  chain.bytes.resize(texels.size() * sizeof(T));
  std::memcpy(chain.bytes.data(), texels.data(), chain.bytes.size());  // little-endian hosts: the device's order
  return chain;
}

}  // namespace

MipChain make_mip_chain(const TextureImage& image, bool srgb) {
  const auto& to_linear = srgb_to_linear_table();
  return box_chain(
      image.width, image.height, image.rgba,
      [&](uint8_t v, uint32_t c) { return (srgb && c < 3) ? to_linear[v] : v / 255.0f; },  // alpha stays linear
      [&](float mean, uint32_t c) {
        return (srgb && c < 3) ? linear_to_srgb_byte(mean)
                               : static_cast<uint8_t>(std::lround(std::clamp(mean, 0.0f, 1.0f) * 255.0f));
      });
}

MipChain make_mip_chain16(const TextureImage& image) {
  return box_chain(
      image.width, image.height, image.rgba16, [](uint16_t v, uint32_t) { return v / 65535.0f; },
      [](float mean, uint32_t) { return static_cast<uint16_t>(std::lround(std::clamp(mean, 0.0f, 1.0f) * 65535.0f)); });
}

}  // namespace fcomb::render
