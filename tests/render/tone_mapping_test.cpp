// Exposure and tone mapping without Vulkan: the PBR Neutral curve at known points and its properties, the exposure
// scale, the clipped-pixel count, and the command-line checks of --exposure and --tonemap.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>

#include "cli/render_options.hpp"
#include "scene/input_error.hpp"
#include "image/tone_mapping.hpp"

namespace fcomb::render::test {
namespace {

constexpr double kTol = 1e-14;

void expect_rgb(const glm::dvec3& got, const glm::dvec3& want, double tol = kTol) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], tol) << "channel " << k;
}

TEST(PbrNeutral, KnownPoints) {
  // Greys by hand from the specification's equations: f = 0.04 above x = 0.08, p = v - 0.04, and above Ks = 0.76
  // the new peak 1 - 0.24^2 / (p + 1 - 1.52); a grey stays grey (the desaturation mixes towards its own level).
  expect_rgb(pbr_neutral(glm::dvec3(0.0)), glm::dvec3(0.0));
  expect_rgb(pbr_neutral(glm::dvec3(0.05)), glm::dvec3(0.05 * 0.05 / 0.16));  // toe: v^2 / (4 F90) = 0.015625
  expect_rgb(pbr_neutral(glm::dvec3(0.5)), glm::dvec3(0.46));
  expect_rgb(pbr_neutral(glm::dvec3(0.8)), glm::dvec3(0.76));           // p = Ks exactly: the last uncompressed value
  expect_rgb(pbr_neutral(glm::dvec3(1.0)), glm::dvec3(239.0 / 275.0));  // 1 - 0.0576 / 0.44
  expect_rgb(pbr_neutral(glm::dvec3(2.0)), glm::dvec3(0.96));           // 1 - 0.0576 / 1.44
  expect_rgb(pbr_neutral(glm::dvec3(10.0)), glm::dvec3(1.0 - 0.0576 / 9.44));
  // Colours: computed with exact rational arithmetic (Python's fractions.Fraction) from the same equations, written
  // independently of this implementation, then rounded to double.
  expect_rgb(pbr_neutral({1.5, 0.5, 0.1}), {0.93872340425531919, 0.34239033899253118, 0.10385711288741598});
  expect_rgb(pbr_neutral({4.0, 1.0, 0.01}), {0.98340356564019449, 0.47393218136277437, 0.30580662455122576});
  expect_rgb(pbr_neutral({0.5, 0.3, 0.05}), {0.46562500000000001, 0.265625, 0.015625});
}

// Below the start of compression the curve only subtracts the offset f (the same from every channel); with every
// channel in [0.08, 0.8] that is F90 = 0.04 exactly (the specification's first note).
TEST(PbrNeutral, OnlyAnOffsetBelowTheCompressionStart) {
  for (double r = 0.08; r <= 0.8; r += 0.06) {
    for (double g = 0.08; g <= 0.8; g += 0.09) {
      for (double b = 0.08; b <= 0.8; b += 0.11) {
        expect_rgb(pbr_neutral({r, g, b}), glm::dvec3(r, g, b) - 0.04);
      }
    }
  }
  // Dark colours (min channel under 0.08): the offset is x - x^2 / 0.16 of the minimum x, the same for all three
  // (while the offset peak stays <= 0.76: (0.07, 0.07, 0.8) is already compressed, 0.7606 > 0.76).
  for (const glm::dvec3 c : {glm::dvec3(0.02, 0.3, 0.7), glm::dvec3(0.0, 0.5, 0.1), glm::dvec3(0.07, 0.07, 0.79)}) {
    const double x = std::min(c.r, std::min(c.g, c.b));
    expect_rgb(pbr_neutral(c), c - (x - x * x / 0.16));
  }
}

TEST(PbrNeutral, MonotoneBoundedAndContinuous) {
  // Along the grey axis and along rays t * colour the largest output channel rises with t and stays below 1.
  for (const glm::dvec3 dir : {glm::dvec3(1.0), glm::dvec3(1.0, 0.4, 0.1), glm::dvec3(0.05, 0.2, 1.0)}) {
    double last = -1.0;
    for (double t = 0.0; t <= 1000.0; t = t < 1.0 ? t + 1e-3 : t * 1.01) {
      const glm::dvec3 out = pbr_neutral(dir * t);
      const double peak = std::max(out.r, std::max(out.g, out.b));
      ASSERT_GE(peak, last) << "t = " << t;
      ASSERT_LT(peak, 1.0) << "t = " << t;
      ASSERT_GE(std::min(out.r, std::min(out.g, out.b)), 0.0) << "t = " << t;
      last = peak;
    }
  }
  // No jump where the compression starts (offset peak 0.76, grey input 0.8) nor where the toe ends (x = 0.08).
  const double eps = 1e-9;
  EXPECT_NEAR(pbr_neutral(glm::dvec3(0.8 + eps)).r, pbr_neutral(glm::dvec3(0.8 - eps)).r, 3 * eps);
  EXPECT_NEAR(pbr_neutral({0.08 + eps, 0.5, 0.5}).g, pbr_neutral({0.08 - eps, 0.5, 0.5}).g, 3 * eps);
}

TEST(PbrNeutral, KeepsTheHue) {
  // The output stays in the plane of the input colour and the white axis: its chroma (colour minus its mean) is
  // parallel to the input's, pointing the same way.
  for (const glm::dvec3 c : {glm::dvec3(1.5, 0.5, 0.1), glm::dvec3(4.0, 1.0, 0.01), glm::dvec3(0.3, 9.0, 2.0)}) {
    const glm::dvec3 in = c - (c.r + c.g + c.b) / 3.0;
    const glm::dvec3 o = pbr_neutral(c);
    const glm::dvec3 out = o - (o.r + o.g + o.b) / 3.0;
    EXPECT_NEAR(glm::length(glm::cross(glm::normalize(in), glm::normalize(out))), 0.0, 1e-12);
    EXPECT_GT(glm::dot(in, out), 0.0);
  }
}

TEST(PbrNeutral, NegativeChannelsCountAsZero) {
  expect_rgb(pbr_neutral({-1.0, 0.5, 0.5}), pbr_neutral({0.0, 0.5, 0.5}));
}

FloatImage row(std::initializer_list<glm::vec3> pixels) {
  FloatImage img(static_cast<uint32_t>(pixels.size()), 1, 1.0f);
  uint32_t x = 0;
  for (const glm::vec3& p : pixels) {
    for (int k = 0; k < 3; ++k) img.at(x, 0)[k] = p[k];
    ++x;
  }
  return img;
}

TEST(DisplayTransform, ExposureScalesByPowersOfTwo) {
  const FloatImage img = row({{0.1f, 0.2f, 0.3f}, {0.25f, 0.5f, 0.0f}});
  const DisplayImage up = apply_display_transform(img, {1.0, ToneMap::none});
  EXPECT_FLOAT_EQ(up.image.at(0, 0)[2], 0.6f);
  EXPECT_FLOAT_EQ(up.image.at(1, 0)[1], 1.0f);
  const DisplayImage down = apply_display_transform(img, {-2.0, ToneMap::none});
  EXPECT_FLOAT_EQ(down.image.at(0, 0)[0], 0.025f);
  EXPECT_FLOAT_EQ(down.image.at(1, 0)[1], 0.125f);
  EXPECT_EQ(down.image.at(1, 0)[3], 1.0f);  // alpha untouched
  EXPECT_DOUBLE_EQ((DisplayTransform{-20.0, ToneMap::none}.scale()), std::ldexp(1.0, -20));
  // Exposure then the tone map: +1 EV on 0.5 grey is pbr_neutral(1.0).
  const DisplayImage both = apply_display_transform(row({{0.5f, 0.5f, 0.5f}}), {1.0, ToneMap::pbr_neutral});
  EXPECT_FLOAT_EQ(both.image.at(0, 0)[0], static_cast<float>(239.0 / 275.0));
}

TEST(DisplayTransform, IdentityCopiesBitForBit) {
  const FloatImage img = row({{0.1f, 7.5f, 1e-30f}, {0.0f, 1.0f, 0.333f}});
  const DisplayImage same = apply_display_transform(img, {0.0, ToneMap::none});
  ASSERT_EQ(same.image.rgba.size(), img.rgba.size());
  for (std::size_t i = 0; i < img.rgba.size(); ++i) {
    EXPECT_EQ(std::bit_cast<uint32_t>(same.image.rgba[i]), std::bit_cast<uint32_t>(img.rgba[i])) << i;
  }
  EXPECT_EQ(same.clipped, 1u);  // 7.5 is clipped by the 8-bit encoding
}

TEST(DisplayTransform, CountsClippedPixels) {
  // Any channel above 1 counts, 1 itself does not, alpha is not a channel here.
  FloatImage img = row({{1.0f, 1.0f, 1.0f}, {0.2f, 1.0001f, 0.2f}, {3.0f, 3.0f, 3.0f}, {0.5f, 0.5f, 0.5f}});
  img.at(3, 0)[3] = 5.0f;
  EXPECT_EQ(count_pixels_over_1(img), 2u);
  const DisplayImage none = apply_display_transform(img, {0.0, ToneMap::none});
  EXPECT_EQ(none.clipped, 2u);
  EXPECT_DOUBLE_EQ(none.clipped_fraction(), 0.5);
  // +1 EV: 0.5 reaches 1 (not over), 1 goes over.
  const DisplayImage brighter = apply_display_transform(img, {1.0, ToneMap::none});
  EXPECT_EQ(brighter.clipped, 3u);
  EXPECT_EQ(brighter.exposed_over_1, 3u);
  // The tone map brings everything under 1; what was over 1 before it is still reported.
  const DisplayImage mapped = apply_display_transform(img, {1.0, ToneMap::pbr_neutral});
  EXPECT_EQ(mapped.clipped, 0u);
  EXPECT_EQ(mapped.exposed_over_1, 3u);
  EXPECT_DOUBLE_EQ(mapped.exposed_over_1_fraction(), 0.75);
  // The largest exposure on the largest radiance the renderer accepts stays finite and under 1.
  const DisplayImage extreme = apply_display_transform(row({{1e9f, 1e9f, 0.0f}}), {20.0, ToneMap::pbr_neutral});
  EXPECT_EQ(extreme.image.non_finite_count(), 0u);
  EXPECT_EQ(extreme.clipped, 0u);
}

TEST(DisplayTransform, ToneMapNames) {
  EXPECT_EQ(parse_tone_map("none"), ToneMap::none);
  EXPECT_EQ(parse_tone_map("pbr-neutral"), ToneMap::pbr_neutral);
  EXPECT_FALSE(parse_tone_map("pbr_neutral").has_value());
  EXPECT_FALSE(parse_tone_map("aces").has_value());
  EXPECT_FALSE(parse_tone_map("").has_value());
  EXPECT_STREQ(to_string(ToneMap::pbr_neutral), "pbr-neutral");
}

TEST(DisplayTransform, CommandLineChecks) {
  CommonCliOptions o;
  EXPECT_EQ(display_transform(o).tone_map, kDefaultToneMap);
  EXPECT_EQ(display_transform(o).exposure_ev, 0.0);
  o.exposure = -20.0;
  o.tonemap = "none";
  EXPECT_EQ(display_transform(o).exposure_ev, -20.0);
  EXPECT_EQ(display_transform(o).tone_map, ToneMap::none);
  for (const double bad : {20.001, -21.0, 1e300, std::nan(""), std::numeric_limits<double>::infinity()}) {
    o.exposure = bad;
    EXPECT_THROW(display_transform(o), InputError) << bad;
  }
  o.exposure = 0.0;
  o.tonemap = "reinhard";
  EXPECT_THROW(display_transform(o), InputError);
}

}  // namespace
}  // namespace fcomb::render::test
