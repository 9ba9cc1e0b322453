#include "image/srgb_encoder.hpp"

#include <algorithm>
#include <bit>

#include "image/srgb.hpp"

namespace fcomb::render {

Srgb8Encoder::Srgb8Encoder() {
  // Positive floats order like their bit patterns, so bisecting the pattern finds the exact first float per code.
  const uint32_t one = std::bit_cast<uint32_t>(1.0f);
  for (int code = 1; code <= 255; ++code) {
    uint32_t lo = 0;    // encodes below `code` (0.0f -> 0)
    uint32_t hi = one;  // encodes to 255 >= code
    while (hi - lo > 1) {
      const uint32_t mid = lo + (hi - lo) / 2;
      if (srgb_encode_8bit(std::bit_cast<float>(mid)) >= code) {
        hi = mid;
      } else {
        lo = mid;
      }
    }
    lower_[static_cast<std::size_t>(code)] = std::bit_cast<float>(hi);
  }
}

uint8_t Srgb8Encoder::encode(float linear) const {
  if (!(linear > 0.0f)) return 0;  // NaN, 0 and negatives, as srgb_encode does
  // Codes whose lower bound is <= linear: the code itself.
  const auto it = std::upper_bound(lower_.begin() + 1, lower_.end(), linear);
  return static_cast<uint8_t>(it - (lower_.begin() + 1));
}

Rgb8Image Srgb8Encoder::encode(const FloatImage& image) const {
  Rgb8Image out{image.width, image.height, std::vector<uint8_t>(std::size_t{image.width} * image.height * 3)};
  for (std::size_t i = 0, n = std::size_t{image.width} * image.height; i < n; ++i) {
    for (std::size_t c = 0; c < 3; ++c) out.rgb[i * 3 + c] = encode(image.rgba[i * 4 + c]);
  }
  return out;
}

}  // namespace fcomb::render
