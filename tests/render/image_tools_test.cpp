// The comparison tools without Vulkan: metrics on known images, the sRGB encoding, the colour ramp, the bitmap font
// and the contact sheet layout.
#include <gtest/gtest.h>

#include <cmath>

#include "render/bitmap_font.hpp"
#include "render/contact_sheet.hpp"
#include "render/heatmap.hpp"
#include "render/image_metrics.hpp"
#include "render/srgb.hpp"

namespace fcomb::render::test {
namespace {

TEST(ImageMetrics, KnownDifferences) {
  FloatImage a(4, 2, 0.5f);
  FloatImage b = a;
  const ImageMetrics same = compare_images(a, b);
  EXPECT_EQ(same.max_abs, 0.0);
  EXPECT_EQ(same.rmse, 0.0);
  EXPECT_FALSE(same.psnr_db.has_value());
  b.at(1, 1)[0] = 0.6f;  // one channel of one pixel off by 0.1
  b.at(2, 0)[3] = 0.0f;  // alpha is ignored
  const ImageMetrics m = compare_images(a, b);
  EXPECT_NEAR(m.max_abs, 0.1, 1e-6);
  EXPECT_NEAR(m.mean_abs, 0.1 / 24.0, 1e-7);
  EXPECT_NEAR(m.rmse, std::sqrt(0.01 / 24.0), 1e-7);
  EXPECT_NEAR(*m.psnr_db, 10.0 * std::log10(24.0 / 0.01), 1e-4);
  EXPECT_NEAR(m.pixels_over_1_255, 1.0 / 8.0, 1e-12);
  b.at(0, 0)[1] = 5.0f;  // clamped to 1 before differencing
  EXPECT_NEAR(compare_images(a, b).max_abs, 0.5, 1e-6);
  b.at(0, 0)[1] = std::nanf("");  // NaN counts as 0
  EXPECT_NEAR(compare_images(a, b).max_abs, 0.5, 1e-6);
  const std::vector<float> d = max_channel_difference(a, b);
  ASSERT_EQ(d.size(), 8u);
  EXPECT_NEAR(d[0], 0.5f, 1e-7);
  EXPECT_NEAR(d[1 * 4 + 1], 0.1f, 1e-6);
  EXPECT_EQ(d[2], 0.0f);  // alpha only
  EXPECT_THROW(compare_images(a, FloatImage(3, 2)), std::invalid_argument);
}

TEST(Srgb, EncodesTheStandardCurve) {
  EXPECT_EQ(srgb_encode_8bit(0.0f), 0);
  EXPECT_EQ(srgb_encode_8bit(1.0f), 255);
  EXPECT_EQ(srgb_encode_8bit(2.0f), 255);
  EXPECT_EQ(srgb_encode_8bit(-1.0f), 0);
  EXPECT_EQ(srgb_encode_8bit(static_cast<float>(srgb_decode(128.0 / 255.0))), 128);
  EXPECT_EQ(srgb_encode_8bit(0.2140f), 127);  // linear 0.214 is sRGB 0.49997
  for (double x : {0.001, 0.01, 0.2, 0.7}) EXPECT_NEAR(srgb_decode(srgb_encode(x)), x, 1e-12);
}

TEST(Heatmap, RampAndLegend) {
  EXPECT_EQ(ramp_color(0.0), (std::array<uint8_t, 3>{0, 0, 4}));
  EXPECT_EQ(ramp_color(1.0), (std::array<uint8_t, 3>{252, 255, 164}));
  EXPECT_EQ(ramp_color(7.0), ramp_color(1.0));
  // Luminance rises monotonically along the ramp.
  double last = -1.0;
  for (int i = 0; i <= 100; ++i) {
    const auto c = ramp_color(i / 100.0);
    const double y = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    EXPECT_GE(y, last - 1e-9);
    last = y;
  }
  const std::vector<float> values(64 * 32, 0.05f);
  const Rgb8Image h = heatmap(values, 64, 32, 0.1, "|a - b|");
  EXPECT_EQ(h.width, 64u);
  EXPECT_EQ(h.height, 32u + legend_height(64));
  const auto mid = ramp_color(0.5);
  EXPECT_EQ(h.at(10, 10)[0], mid[0]);
  EXPECT_EQ(short_number(0.0419812), "0.042");
  EXPECT_EQ(short_number(1.5e-5), "1.5e-05");
}

TEST(BitmapFont, DrawsKnownGlyphs) {
  EXPECT_EQ(glyph('A'), glyph('a'));
  EXPECT_NE(glyph('a'), glyph('?'));
  EXPECT_EQ(glyph('~'), glyph('?'));  // unknown characters draw as '?'
  EXPECT_EQ(text_width("f_comb", 2), (6 * 6 - 1) * 2);
  Rgb8Image img{20, 10, std::vector<uint8_t>(20 * 10 * 3, 0)};
  draw_text(img, 0, 0, "1", 1, {255, 255, 255});
  // '1': row 0 is 00100, row 6 is 01110.
  EXPECT_EQ(img.at(2, 0)[0], 255);
  EXPECT_EQ(img.at(0, 0)[0], 0);
  EXPECT_EQ(img.at(1, 6)[0], 255);
  draw_text(img, 18, 8, "mmm", 3, {255, 0, 0});  // clipped, must not crash
}

TEST(ContactSheet, LaysOutOneColumnPerModel) {
  SheetColumn ref{"blinn_phong n=80", FloatImage(800, 200, 0.5f), std::nullopt, ""};
  SheetColumn kv{"f_kv n=80", FloatImage(800, 200, 0.25f), Rgb8Image{800, 240, std::vector<uint8_t>(800 * 240 * 3, 9)},
                 "max 0.28"};
  const Rgb8Image sheet = contact_sheet({ref, kv}, "title");
  // 800 px renders are halved to 400 px tiles.
  EXPECT_EQ(sheet.width, 8u + 2u * (400u + 8u));
  EXPECT_GT(sheet.height, 100u + 120u);
  const FloatImage half = downscale(FloatImage(4, 4, 1.0f), 2);
  EXPECT_EQ(half.width, 2u);
  EXPECT_EQ(half.at(1, 1)[0], 1.0f);
}

}  // namespace
}  // namespace fcomb::render::test
