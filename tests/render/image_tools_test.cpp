// The comparison tools without Vulkan: metrics on known images, the sRGB encoding, the colour map, the label text
// and the contact sheet layout.
#include <gtest/gtest.h>

#include <cmath>

#include "image/contact_sheet.hpp"
#include "image/heatmap.hpp"
#include "image/image_metrics.hpp"
#include "scene/input_error.hpp"
#include "image/srgb.hpp"
#include "image/text.hpp"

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
  b.at(0, 0)[1] = 5.0f;  // linear values: not clamped to 1 before differencing (they were before tone mapping)
  EXPECT_NEAR(compare_images(a, b).max_abs, 4.5, 1e-6);
  const std::vector<float> d = max_channel_difference(a, b);
  ASSERT_EQ(d.size(), 8u);
  EXPECT_NEAR(d[0], 4.5f, 1e-6);
  EXPECT_NEAR(d[1 * 4 + 1], 0.1f, 1e-6);
  EXPECT_EQ(d[2], 0.0f);  // alpha only
  EXPECT_THROW(compare_images(a, FloatImage(3, 2)), std::invalid_argument);
  b.at(0, 0)[1] = std::nanf("");  // NaN has no difference: refused, not counted as 0 as the clamp did
  EXPECT_THROW(compare_images(a, b), std::invalid_argument);
  EXPECT_THROW(max_channel_difference(a, b), std::invalid_argument);
}

// Two highlights above 1 that differ: a clamp to [0, 1] made them equal; the linear metrics see the difference.
TEST(ImageMetrics, HighlightsAboveOneAreCompared) {
  FloatImage a(2, 2, 0.5f);
  FloatImage b = a;
  for (int k = 0; k < 3; ++k) {
    a.at(1, 0)[k] = 1.6f;
    b.at(1, 0)[k] = 1.2f;
  }
  const ImageMetrics m = compare_images(a, b);
  EXPECT_NEAR(m.max_abs, 0.4, 1e-6);
  EXPECT_NEAR(m.mean_abs, 0.4 * 3 / 12.0, 1e-7);
  EXPECT_NEAR(m.pixels_over_1_255, 0.25, 1e-12);
  EXPECT_NEAR(max_channel_difference(a, b)[1], 0.4f, 1e-6);
  // PSNR keeps peak 1 whatever the images' largest value (OpenImageIO's own takes that value, 1.6, as the peak).
  EXPECT_NEAR(*m.psnr_db, 10.0 * std::log10(12.0 / (3 * 0.4 * 0.4)), 1e-4);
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

std::array<uint8_t, 3> pixel(const Rgb8Image& img, uint32_t x, uint32_t y) {
  return {img.at(x, y)[0], img.at(x, y)[1], img.at(x, y)[2]};
}

TEST(Heatmap, InfernoAndLegend) {
  // Columns 0, 1/4, 1/2, 3/4, 1 of the scale (and above: saturates), rows alike.
  const uint32_t w = 64, h = 32;
  std::vector<float> values(w * h);
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; ++x) values[y * w + x] = static_cast<float>(std::min(x / 10, 5u)) * 0.025f;
  }
  const Rgb8Image img = heatmap(values, w, h, 0.1, "|a - b|");
  EXPECT_EQ(img.width, w);
  EXPECT_EQ(img.height, h + legend_height(w));
  // matplotlib's inferno at 0, 1/4, 1/2, 3/4 and 1 (sRGB), within one code.
  const std::array<std::array<int, 3>, 5> inferno{
      {{0, 0, 4}, {87, 16, 110}, {188, 55, 84}, {249, 142, 9}, {252, 255, 164}}};
  for (uint32_t i = 0; i < 5; ++i) {
    const auto c = pixel(img, i * 10 + 5, 10);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], inferno[i][k], 1) << "stop " << i << " channel " << k;
  }
  EXPECT_EQ(pixel(img, 0, 0), (std::array<uint8_t, 3>{0, 0, 4}));
  EXPECT_EQ(pixel(img, 63, 31), (std::array<uint8_t, 3>{252, 255, 164}));  // 0.125 >= scale saturates
  // The legend bar (8 px margins, 6 rows below the image) runs 0 to 1 with rising luminance.
  const uint32_t bar_y = h + 8;
  EXPECT_EQ(pixel(img, 8, bar_y), (std::array<uint8_t, 3>{0, 0, 4}));
  EXPECT_EQ(pixel(img, w - 9, bar_y), (std::array<uint8_t, 3>{252, 255, 164}));
  double last = -1.0;
  for (uint32_t x = 8; x < w - 8; ++x) {
    const auto c = pixel(img, x, bar_y);
    const double y = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    EXPECT_GE(y, last - 1e-9);
    last = y;
  }
  EXPECT_EQ(pixel(img, 2, bar_y), (std::array<uint8_t, 3>{32, 32, 32}));  // legend background
  EXPECT_EQ(short_number(0.0419812), "0.042");
  EXPECT_EQ(short_number(1.5e-5), "1.5e-05");
}

TEST(LabelText, DrawsWithTheDebianFont) {
  EXPECT_NO_THROW(label_font());
  EXPECT_THROW(require_font("/nonexistent/font.ttf"), fcomb::io::InputFailure);
  EXPECT_EQ(text_width("", 16), 0);
  EXPECT_GT(text_width("f_comb", 16), text_width("f_c", 16));
  EXPECT_GT(text_width("f_comb", 16), text_width("f_comb", 9));
  Rgb8Image img{40, 30, std::vector<uint8_t>(40 * 30 * 3, 0)};
  draw_text(img, 2, 4, "1", 16, {255, 255, 255});
  int lit = 0, outside = 0;
  for (uint32_t y = 0; y < img.height; ++y) {
    for (uint32_t x = 0; x < img.width; ++x) {
      const bool on = img.at(x, y)[0] > 0;
      lit += on ? 1 : 0;
      outside += on && (x < 2 || x > 2 + static_cast<uint32_t>(text_width("1", 16)) || y < 4 || y >= 4 + 16) ? 1 : 0;
    }
  }
  EXPECT_GT(lit, 10);     // the glyph is drawn
  EXPECT_EQ(outside, 0);  // inside its line, right of x and below the top
  Rgb8Image clipped{40, 30, std::vector<uint8_t>(40 * 30 * 3, 0)};
  draw_text(clipped, 2, 4, "1", 16, {255, 255, 255}, 0, 10);
  for (uint32_t y = 10; y < clipped.height; ++y) {
    for (uint32_t x = 0; x < clipped.width; ++x) ASSERT_EQ(clipped.at(x, y)[0], 0) << x << "," << y;
  }
  draw_text(img, 30, 25, "mmm", 16, {255, 0, 0});  // off the edge: clipped, must not crash
  fill_rect(img, -5, -5, 10, 10, {7, 8, 9});
  EXPECT_EQ(pixel(img, 4, 4), (std::array<uint8_t, 3>{7, 8, 9}));
  EXPECT_EQ(pixel(img, 5, 5)[0] == 7 && pixel(img, 5, 5)[1] == 8, false);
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
