// The viewer's table encoder is srgb_encode_8bit exactly: around every code boundary, on a dense sample of the float
// bit patterns in [0, 1], and on the special values.
#include <bit>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "image/srgb.hpp"
#include "image/srgb_encoder.hpp"

namespace fcomb::render {
namespace {

TEST(Srgb8Encoder, EqualsTheEncoderAroundEveryBoundary) {
  const Srgb8Encoder e;
  for (int code = 1; code <= 255; ++code) {
    const uint32_t b = std::bit_cast<uint32_t>(e.lower_bound(code));
    for (uint32_t d = 0; d <= 8; ++d) {
      for (const uint32_t bits : {b - d, b + d}) {
        const float x = std::bit_cast<float>(bits);
        ASSERT_EQ(e.encode(x), srgb_encode_8bit(x)) << "x = " << x << ", code " << code;
      }
    }
    EXPECT_EQ(srgb_encode_8bit(e.lower_bound(code)), code);
  }
}

TEST(Srgb8Encoder, EqualsTheEncoderOnADenseSample) {
  const Srgb8Encoder e;
  const uint32_t one = std::bit_cast<uint32_t>(1.0f);
  for (uint32_t bits = 0; bits <= one + 64; bits += 61) {  // ~17 million floats, every exponent in [0, 1]
    const float x = std::bit_cast<float>(bits);
    ASSERT_EQ(e.encode(x), srgb_encode_8bit(x)) << "x = " << x;
  }
}

TEST(Srgb8Encoder, SpecialValuesAndImages) {
  const Srgb8Encoder e;
  for (const float x : {0.0f, -0.0f, -1.0f, 1.0f, 2.0f, 1e30f, std::numeric_limits<float>::infinity(),
                        -std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN(),
                        std::numeric_limits<float>::denorm_min()}) {
    EXPECT_EQ(e.encode(x), srgb_encode_8bit(x)) << "x = " << x;
  }
  FloatImage img(7, 3);
  for (std::size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = static_cast<float>(i) / 83.0f - 0.05f;
  const Rgb8Image a = e.encode(img);
  const Rgb8Image b = to_srgb8(img);
  EXPECT_EQ(a.rgb, b.rgb);
}

}  // namespace
}  // namespace fcomb::render
