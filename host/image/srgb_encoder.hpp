// srgb_encode_8bit (srgb.hpp) for whole images without a pow per channel, for the live viewer: the 255 code
// boundaries are found once, exactly, by bisection over float bit patterns (the encoding is monotone in the float),
// and each channel is then 8 comparisons. The result equals to_srgb8 byte for byte (tested on every boundary and a
// dense sample of [0, 1], and end to end by tests/view against `fcomb render`'s PNG).
// Why it exists (1024x768 teapot and robot renders, best of 7, shared 2-core machine): 21-33 ms a frame, against
// 51-85 ms for srgb_encode_8bit's pow and 34 ms for OpenImageIO's colorconvert, which is also not byte-identical to the
// PNG encoder (srgb.hpp) as the viewer's test requires.
#pragma once

#include <array>
#include <cstdint>

#include "image/float_image.hpp"
#include "image/image_output.hpp"

namespace fcomb::render {

class Srgb8Encoder {
 public:
  Srgb8Encoder();
  uint8_t encode(float linear) const;               // == srgb_encode_8bit(linear), NaN and negatives -> 0
  Rgb8Image encode(const FloatImage& image) const;  // == to_srgb8(image)
  // The smallest float that encodes to `code` or more (code 1..255).
  float lower_bound(int code) const { return lower_[static_cast<std::size_t>(code)]; }

 private:
  std::array<float, 256> lower_{};  // [0] unused
};

}  // namespace fcomb::render
