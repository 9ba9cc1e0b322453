#include "render/texture_mips.hpp"

#include <algorithm>
#include <array>
#include <cmath>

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

}  // namespace

MipChain make_mip_chain(const TextureImage& image, bool srgb) {
  MipChain chain;
  uint32_t w = image.width;
  uint32_t h = image.height;
  chain.levels = 1;
  while (std::max(w >> (chain.levels - 1), h >> (chain.levels - 1)) > 1) ++chain.levels;
  chain.offsets.push_back(0);
  chain.bytes = image.rgba;
  const auto& to_linear = srgb_to_linear_table();
  for (uint32_t level = 1; level < chain.levels; ++level) {
    const uint32_t pw = w;
    const uint32_t ph = h;
    w = std::max(w / 2, 1u);
    h = std::max(h / 2, 1u);
    const uint64_t parent = chain.offsets.back();
    const uint64_t offset = chain.bytes.size();
    chain.offsets.push_back(offset);
    chain.bytes.resize(offset + uint64_t{w} * h * 4);
    for (uint32_t y = 0; y < h; ++y) {
      for (uint32_t x = 0; x < w; ++x) {
        const uint32_t xs[2] = {std::min(2 * x, pw - 1), std::min(2 * x + 1, pw - 1)};
        const uint32_t ys[2] = {std::min(2 * y, ph - 1), std::min(2 * y + 1, ph - 1)};
        for (uint32_t c = 0; c < 4; ++c) {
          float sum = 0.0f;
          for (uint32_t sy : ys) {
            for (uint32_t sx : xs) {
              const uint8_t v = chain.bytes[parent + (uint64_t{sy} * pw + sx) * 4 + c];
              sum += (srgb && c < 3) ? to_linear[v] : v / 255.0f;  // alpha is linear in sRGB formats too
            }
          }
          const float mean = sum * 0.25f;
          chain.bytes[offset + (uint64_t{y} * w + x) * 4 + c] =
              (srgb && c < 3) ? linear_to_srgb_byte(mean)
                              : static_cast<uint8_t>(std::lround(std::clamp(mean, 0.0f, 1.0f) * 255.0f));
        }
      }
    }
  }
  return chain;
}

}  // namespace fcomb::render
