// glTF materials as the renderer uses them (docs/rendering.md, "Materials"): base colour textures (sRGB) and
// samplers, per-pixel roughness, normal maps in both frames, emission, KHR_texture_transform, alpha masks,
// back-face culling, image sources and limits, and a real textured asset (the shared Cube) when it is present.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <random>

#include "render/gpu_textures.hpp"
#include "scene/input_error.hpp"
#include "cli/render_report.hpp"
#include "scene/texture_decode.hpp"
#include "scene/texture_mips.hpp"
#include "render_fixture.hpp"

namespace fcomb::render::test {
namespace {

constexpr uint32_t kSize = 64;
// Quadrant centres of the quad (uv 0.25 / 0.75) in a kSize image: the quad spans about pixels 7..57.
constexpr uint32_t kLo = 19;
constexpr uint32_t kHi = 44;

double srgb_to_linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

class TextureRenderTest : public RenderTest {
 protected:
  Scene load_quad(const QuadSceneDesc& d, const char* name = "quad.gltf") {
    write_quad_scene(dir / name, quad_scene(d));
    return load_scene(dir / name);
  }
  FloatImage draw(const Scene& s, const std::string& model = "blinn_phong") {
    return render(s, model, kSize, VK_SAMPLE_COUNT_1_BIT).image;
  }
  static double channel(const FloatImage& img, uint32_t x, uint32_t y, int c) { return img.at(x, y)[c]; }
  static double max_abs_diff(const FloatImage& a, const FloatImage& b) {
    double worst = 0.0;
    for (std::size_t i = 0; i < a.rgba.size(); ++i) worst = std::max(worst, double{std::abs(a.rgba[i] - b.rgba[i])});
    return worst;
  }
};

QuadTexture checker() {
  TestImage img = TestImage::solid(2, 2, {0, 0, 0, 255});
  img.set(0, 0, {255, 0, 0, 255});      // top-left red
  img.set(1, 0, {0, 255, 0, 255});      // top-right green
  img.set(0, 1, {0, 0, 255, 255});      // bottom-left blue
  img.set(1, 1, {128, 128, 128, 255});  // bottom-right sRGB grey
  return {img};
}

TEST_F(TextureRenderTest, CheckerBaseColourLandsWhereItsTexelsAre) {
  QuadSceneDesc d;
  d.roughness = 0.2;  // n ~ 1250: no highlight at the quadrant centres
  d.base_color_texture = checker();
  const Scene scene = load_quad(d);
  const FloatImage img = draw(scene);
  const double ambient = channel(img, kHi, kHi, 0) - srgb_to_linear(128.0 / 255.0);  // what the grey adds over 0.216
  // Red, green, blue: the lit texel's channel near 1 (N.L = 1, E = pi), the others near the ambient floor.
  EXPECT_GT(channel(img, kLo, kLo, 0), 0.9);
  EXPECT_LT(channel(img, kLo, kLo, 1), 0.05);
  EXPECT_GT(channel(img, kHi, kLo, 1), 0.9);
  EXPECT_LT(channel(img, kHi, kLo, 0), 0.05);
  EXPECT_GT(channel(img, kLo, kHi, 2), 0.9);
  EXPECT_LT(channel(img, kLo, kHi, 1), 0.05);
  // sRGB texel 128 decodes to linear 0.216 (an UNORM view would give 0.502).
  EXPECT_NEAR(ambient, 0.0, 0.03);
  EXPECT_EQ(img.non_finite_count(), 0u);
}

TEST_F(TextureRenderTest, TextureTransformOffsetShiftsTheChecker) {
  QuadSceneDesc d;
  d.roughness = 0.2;
  d.base_color_texture = checker();
  d.base_color_texture->transform_offset = std::array<double, 2>{0.5, 0.0};
  const FloatImage img = draw(load_quad(d));
  // uv (0.25, 0.25) samples (0.75, 0.25): the green texel, and the top-right quadrant wraps round to red.
  EXPECT_GT(channel(img, kLo, kLo, 1), 0.9);
  EXPECT_LT(channel(img, kLo, kLo, 0), 0.05);
  EXPECT_GT(channel(img, kHi, kLo, 0), 0.9);
}

TEST_F(TextureRenderTest, ImageSourcesGiveTheSameRender) {
  QuadSceneDesc d;
  d.base_color_texture = checker();
  const FloatImage uri = draw(load_quad(d, "uri.gltf"));
  d.source = ImageSource::buffer_view;
  const FloatImage view = draw(load_quad(d, "view.gltf"));
  d.source = ImageSource::external_file;
  const FloatImage file = draw(load_quad(d, "file.gltf"));
  EXPECT_EQ(max_abs_diff(uri, view), 0.0);
  EXPECT_EQ(max_abs_diff(uri, file), 0.0);
  EXPECT_GT(channel(uri, kLo, kLo, 0), 0.9);
}

// A roughness texture of one value must shade as the same roughnessFactor does without it, for exact Blinn-Phong
// (pow with the per-pixel n) and for the minimax F_COMB (the shader's per-pixel block against the host's, within
// the two fits' errors, ~0.006 each).
TEST_F(TextureRenderTest, UniformRoughnessTextureMatchesTheFactor) {
  QuadSceneDesc plain;
  plain.base_color = {0.0, 0.0, 0.0, 1.0};  // specular only
  plain.roughness = 115.0 / 255.0;
  plain.subdivisions = 8;
  QuadSceneDesc textured = plain;
  textured.roughness = 1.0;
  textured.metallic_roughness_texture = QuadTexture{TestImage::solid(4, 4, {0, 115, 0, 255})};
  const Scene a = load_quad(plain, "plain.gltf");
  const Scene b = load_quad(textured, "textured.gltf");
  for (const char* model : {"blinn_phong", "f_comb_minimax", "f_comb_minimax_pp"}) {
    SCOPED_TRACE(model);
    const Rendered rb = render(b, model, kSize, VK_SAMPLE_COUNT_1_BIT);
    ASSERT_EQ(rb.plan.per_pixel_n.size(), 1u);
    EXPECT_TRUE(rb.plan.per_pixel_n[0]);
    const FloatImage ia = draw(a, model);
    EXPECT_GT(brightest(ia).value, 0.5);  // the highlight is there to compare
    EXPECT_LT(max_abs_diff(ia, rb.image), std::string(model) == "blinn_phong" ? 1e-3 : 0.015);
  }
  // Without a per-pixel form the texture cannot drive n: the plan says so, and the factor's n is used.
  const Rendered fc = render(b, "f_comb", kSize, VK_SAMPLE_COUNT_1_BIT);
  EXPECT_FALSE(fc.plan.per_pixel_n[0]);
  ASSERT_EQ(fc.plan.warnings.size(), 1u);
  EXPECT_NE(fc.plan.warnings[0].find("no per-pixel form"), std::string::npos);
}

// A 16-bit roughness texture keeps its 16 bits (R16G16B16A16_UNORM): texel 29683 is r = 0.45293, half an 8-bit code
// from both neighbours, and must shade as roughnessFactor 0.45293 does; its 8-bit rounding (115, r = 0.45098)
// shades measurably differently (n 46.35 against 45.52), which is what the 8-bit path gave.
TEST_F(TextureRenderTest, SixteenBitRoughnessKeepsItsPrecision) {
  constexpr uint16_t kTexel = 29683;
  QuadSceneDesc plain;
  plain.base_color = {0.0, 0.0, 0.0, 1.0};
  plain.roughness = kTexel / 65535.0;
  plain.subdivisions = 8;
  QuadSceneDesc wide = plain;
  wide.roughness = 1.0;
  std::vector<uint16_t> texels;
  for (int i = 0; i < 16; ++i) texels.insert(texels.end(), {0, kTexel, 0, 65535});
  wide.metallic_roughness_texture = QuadTexture{TestImage::solid(1, 1, {0, 0, 0, 0})};
  wide.metallic_roughness_texture->png = encode_png16(4, 4, texels);
  QuadSceneDesc narrow = wide;
  narrow.metallic_roughness_texture = QuadTexture{TestImage::solid(4, 4, {0, 115, 0, 255})};
  const Scene a = load_quad(plain, "plain.gltf");
  const Scene b = load_quad(wide, "wide.gltf");
  const Scene c = load_quad(narrow, "narrow.gltf");
  ASSERT_EQ(b.images.size(), 1u);
  ASSERT_EQ(b.images[0].rgba16.size(), 64u);
  EXPECT_EQ(b.images[0].rgba16[1], kTexel);
  EXPECT_EQ(b.images[0].rgba[1], 115);  // the 8-bit rounding kept for sRGB slots
  EXPECT_EQ(scene_json(b)["images_16_bit"], 1);
  const FloatImage ia = draw(a);
  EXPECT_GT(brightest(ia).value, 0.5);
  const Rendered rb = render(b, "blinn_phong", kSize, VK_SAMPLE_COUNT_1_BIT);
  ASSERT_TRUE(rb.plan.per_pixel_n[0]);
  const double wide_diff = max_abs_diff(ia, rb.image), narrow_diff = max_abs_diff(ia, draw(c));
  EXPECT_LT(wide_diff, 5e-4);
  EXPECT_GT(narrow_diff, 4 * wide_diff + 1e-3) << "the 8-bit texel should differ; wide " << wide_diff;
}

// Left half smooth, right half rough: the highlight (centred, light and camera on the axis) reaches further into
// the rough half. Black base colour, so every value is specular.
TEST_F(TextureRenderTest, RoughnessTextureChangesTheHighlightWidth) {
  QuadSceneDesc d;
  d.base_color = {0.0, 0.0, 0.0, 1.0};
  d.roughness = 1.0;
  d.subdivisions = 8;
  TestImage mr = TestImage::solid(2, 1, {0, 50, 0, 255});  // left: r = 0.2, n ~ 1350
  mr.set(1, 0, {0, 160, 0, 255});                          // right: r = 0.63, n ~ 11
  d.metallic_roughness_texture = QuadTexture{mr};
  const FloatImage img = draw(load_quad(d));
  const uint32_t row = kSize / 2;
  uint32_t left = 0, right = 0;
  for (uint32_t x = 0; x < kSize / 2 - 1; ++x) left += channel(img, x, row, 0) > 0.3 ? 1 : 0;
  for (uint32_t x = kSize / 2 + 1; x < kSize; ++x) right += channel(img, x, row, 0) > 0.3 ? 1 : 0;
  EXPECT_GT(right, left + 10) << "left " << left << ", right " << right;
  EXPECT_GT(left, 0u);  // the smooth half still has its narrow highlight
}

// A normal map tilted 30 degrees towards +Y, lit from 30 degrees above: N.L = 1 (cos 0) where the frame is right,
// 0.5 (cos 60) where the bitangent points the wrong way, 0.866 without the map. Both frames (TANGENT, derivatives)
// must agree.
TEST_F(TextureRenderTest, NormalMapTiltsTheShadingInBothFrames) {
  QuadSceneDesc d;
  d.roughness = 0.2;
  d.light_elevation_deg = 30.0;
  const FloatImage flat = draw(load_quad(d, "flat.gltf"));
  // Encoded (0, sin 30, cos 30): (128, 191, 238).
  d.normal_texture = QuadTexture{TestImage::solid(4, 4, {128, 191, 238, 255})};
  const FloatImage derivative = draw(load_quad(d, "derivative.gltf"));
  d.tangents = true;
  const FloatImage tangent = draw(load_quad(d, "tangent.gltf"));
  const double ambient = channel(flat, kLo, kLo, 0) - std::cos(30.0 * 3.14159265358979 / 180.0);
  EXPECT_NEAR(channel(tangent, kLo, kLo, 0) - ambient, 1.0, 0.02);
  EXPECT_NEAR(channel(derivative, kLo, kLo, 0) - ambient, 1.0, 0.02);
  EXPECT_NEAR(channel(derivative, kHi, kHi, 0), channel(tangent, kHi, kHi, 0), 0.01);
  // A flat map (128, 128, 255) changes nothing beyond its 8-bit rounding.
  d.normal_texture = QuadTexture{TestImage::solid(4, 4, {128, 128, 255, 255})};
  const FloatImage flat_map = draw(load_quad(d, "flatmap.gltf"));
  EXPECT_NEAR(channel(flat_map, kLo, kLo, 0), channel(flat, kLo, kLo, 0), 0.01);
}

// Back faces of a double-sided quad with the same map: the back's normal is the front's negated, (0, -0.5, -0.866)
// in world space, so a light from behind and above gives N.L = cos 60 = 0.5 and one from behind and below N.L = 1.
// (Negating N alone would mirror the tilt: 1 and 0.5, the other way round.) Both frames.
TEST_F(TextureRenderTest, NormalMapOnABackFaceIsTheFrontsTurnedOver) {
  QuadSceneDesc d;
  d.roughness = 0.2;
  d.double_sided = true;
  d.camera_behind = true;
  d.light_behind = true;
  d.light_elevation_deg = 30.0;
  const FloatImage flat = draw(load_quad(d, "flat.gltf"));
  const double ambient = channel(flat, kLo, kLo, 0) - std::cos(30.0 * 3.14159265358979 / 180.0);
  d.normal_texture = QuadTexture{TestImage::solid(4, 4, {128, 191, 238, 255})};
  for (bool tangents : {false, true}) {
    SCOPED_TRACE(tangents ? "TANGENT" : "derivative frame");
    d.tangents = tangents;
    d.light_elevation_deg = 30.0;
    const FloatImage above = draw(load_quad(d, "above.gltf"));
    EXPECT_NEAR(channel(above, kLo, kLo, 0) - ambient, 0.5, 0.02);
    d.light_elevation_deg = -30.0;
    const FloatImage below = draw(load_quad(d, "below.gltf"));
    EXPECT_NEAR(channel(below, kLo, kLo, 0) - ambient, 1.0, 0.02);
  }
}

// Occlusion darkens the ambient term only: radiance = ambient * base * (1 + strength * (texel - 1)) + the lights'.
// The texel is linear (no sRGB decode): 128 is 0.502.
TEST_F(TextureRenderTest, OcclusionScalesTheAmbientTermByItsStrength) {
  QuadSceneDesc d;
  d.roughness = 0.2;
  const FloatImage none = draw(load_quad(d, "none.gltf"));
  const double ambient = channel(none, kLo, kLo, 0) - 1.0;  // white, N.L = 1
  ASSERT_GT(ambient, 0.005);
  const double occ = 128.0 / 255.0;
  for (double strength : {1.0, 0.5}) {
    SCOPED_TRACE(strength);
    d.occlusion_texture = QuadTexture{TestImage::solid(2, 2, {128, 0, 0, 255})};
    d.occlusion_texture->scale = strength;
    const FloatImage img = draw(load_quad(d, "occluded.gltf"));
    EXPECT_NEAR(channel(img, kLo, kLo, 0) - 1.0, ambient * (1.0 + strength * (occ - 1.0)), 2e-4);
  }
}

// TEXCOORD_1 mirrors u. The base colour texture on set 1 shows the checker mirrored left to right; the texture
// transform's texCoord overrides the textureInfo's either way.
TEST_F(TextureRenderTest, SecondTexcoordSetAndTheTransformsOverride) {
  QuadSceneDesc d;
  d.roughness = 0.2;
  d.uv1_mirrored = true;
  d.base_color_texture = checker();
  const auto top_left_is = [&](const FloatImage& img, int c) {
    return channel(img, kLo, kLo, c) > 0.9 && channel(img, kLo, kLo, (c + 1) % 3) < 0.05 &&
           channel(img, kLo, kLo, (c + 2) % 3) < 0.05;
  };
  EXPECT_TRUE(top_left_is(draw(load_quad(d, "set0.gltf")), 0));  // red
  d.base_color_texture->tex_coord = 1;
  const FloatImage set1 = draw(load_quad(d, "set1.gltf"));
  EXPECT_TRUE(top_left_is(set1, 1));              // green: the top-right texel
  EXPECT_GT(channel(set1, kHi, kLo, 0), 0.9);     // red on the right
  EXPECT_GT(channel(set1, kHi, kHi, 2), 0.9);     // blue at the bottom right
  d.base_color_texture->transform_tex_coord = 0;  // the override wins over texCoord 1
  EXPECT_TRUE(top_left_is(draw(load_quad(d, "override0.gltf")), 0));
  d.base_color_texture->tex_coord = 0;
  d.base_color_texture->transform_tex_coord = 1;
  EXPECT_TRUE(top_left_is(draw(load_quad(d, "override1.gltf")), 1));
}

// The extension's own example (its README, "Example JSON") rotates by +pi/2 with offset (0, 1): uv' = (v, 1 - u),
// the image turned clockwise on the quad. The quad's top-left (uv 0.25, 0.25) samples (0.25, 0.75), the blue texel;
// its top-right the red, bottom-left the grey, bottom-right the green. The other sign of the rotation (the listing's
// matrix read as column-major, KhronosGroup/glTF#1563) would put green at the top-left.
TEST_F(TextureRenderTest, TextureTransformRotationTurnsTheImageClockwise) {
  QuadSceneDesc d;
  d.roughness = 0.2;
  d.base_color_texture = checker();
  d.base_color_texture->transform_rotation = 1.57079632679;
  d.base_color_texture->transform_offset = std::array<double, 2>{0.0, 1.0};
  const FloatImage img = draw(load_quad(d));
  EXPECT_GT(channel(img, kLo, kLo, 2), 0.9);  // blue
  EXPECT_LT(channel(img, kLo, kLo, 1), 0.05);
  EXPECT_GT(channel(img, kHi, kLo, 0), 0.9);  // red
  EXPECT_LT(channel(img, kHi, kLo, 1), 0.05);
  EXPECT_GT(channel(img, kHi, kHi, 1), 0.9);  // green
  EXPECT_LT(channel(img, kHi, kHi, 0), 0.05);
  EXPECT_LT(std::abs(channel(img, kLo, kHi, 0) - channel(img, kLo, kHi, 2)), 0.01);  // grey
}

// Scale 2 in u takes uv to [0, 2]: at u = 0.625 and 0.875 (u' = 1.25, 1.75) REPEAT samples red then green,
// CLAMP_TO_EDGE green twice, MIRRORED_REPEAT green then red. Texture: red | green.
TEST_F(TextureRenderTest, WrapModesDecideWhatLiesPastTheEdge) {
  TestImage img = TestImage::solid(2, 1, {255, 0, 0, 255});
  img.set(1, 0, {0, 255, 0, 255});
  const uint32_t x_at[4] = {13, 25, 38, 50};  // u = 0.125, 0.375, 0.625, 0.875
  struct Case {
    int wrap;
    const char* colours;  // r or g at each x
  };
  for (const Case c : {Case{10497, "rgrg"}, Case{33071, "rggg"}, Case{33648, "rggr"}}) {
    SCOPED_TRACE(c.wrap);
    QuadSceneDesc d;
    d.roughness = 0.2;
    d.base_color_texture = QuadTexture{img};
    d.base_color_texture->wrap = c.wrap;
    d.base_color_texture->transform_scale = std::array<double, 2>{2.0, 1.0};
    const FloatImage out = draw(load_quad(d));
    for (int i = 0; i < 4; ++i) {
      const int lit = c.colours[i] == 'r' ? 0 : 1;
      EXPECT_GT(channel(out, x_at[i], kLo, lit), 0.9) << "x " << x_at[i];
      EXPECT_LT(channel(out, x_at[i], kLo, 1 - lit), 0.05) << "x " << x_at[i];
    }
  }
}

// A 256 x 256 one-texel checker of sRGB black and white seen across ~50 pixels (LOD ~2.4): trilinear filtering reads
// the generated mips, which average in linear light to 0.5 everywhere; NEAREST without mips aliases to texels of 0
// and 1. Values are divided by a white texture's render.
TEST_F(TextureRenderTest, TrilinearFilteringReadsTheMipChain) {
  TestImage fine = TestImage::solid(256, 256, {0, 0, 0, 255});
  for (uint32_t y = 0; y < 256; ++y) {
    for (uint32_t x = (y % 2); x < 256; x += 2) fine.set(x, y, {255, 255, 255, 255});
  }
  QuadSceneDesc d;
  d.roughness = 0.2;
  d.base_color_texture = QuadTexture{TestImage::solid(2, 2, {255, 255, 255, 255})};
  const FloatImage white = draw(load_quad(d, "white.gltf"));
  d.base_color_texture = QuadTexture{fine, 9729, 9987};  // LINEAR, LINEAR_MIPMAP_LINEAR
  const FloatImage trilinear = draw(load_quad(d, "trilinear.gltf"));
  d.base_color_texture = QuadTexture{fine};  // NEAREST, NEAREST
  const FloatImage nearest = draw(load_quad(d, "nearest.gltf"));
  double tri_lo = 1e9, tri_hi = -1e9;
  uint32_t dark = 0, bright = 0;
  for (uint32_t y = kLo - 3; y <= kLo + 3; ++y) {
    for (uint32_t x = kLo - 3; x <= kLo + 3; ++x) {
      const double w = channel(white, x, y, 1);
      ASSERT_GT(w, 0.5);
      const double t = channel(trilinear, x, y, 1) / w;
      tri_lo = std::min(tri_lo, t);
      tri_hi = std::max(tri_hi, t);
      const double n = channel(nearest, x, y, 1) / w;
      dark += n < 0.1 ? 1 : 0;
      bright += n > 0.9 ? 1 : 0;
    }
  }
  EXPECT_GT(tri_lo, 0.45);
  EXPECT_LT(tri_hi, 0.55);
  EXPECT_GT(dark, 5u);
  EXPECT_GT(bright, 5u);
}

// Magnified (16 texels over ~100 pixels, LOD < 0), a texture with mips must render as the same texture without:
// both sample level 0. On lavapipe the implicit derivatives of a uv computed from the Materials buffer broke at
// every triangle edge (helper lanes read the buffer as 0; tests/render/mip_repro/), which gave lines along the 12 x 12
// mesh's edges (max difference 0.5 in the old shader); the shader now samples with the varyings' gradients. Held
// for the base colour and the per-pixel roughness, with 1 and 4 samples, and through a texture transform.
TEST_F(TextureRenderTest, MagnifiedMipmappedTextureEqualsTheUnmipmappedOne) {
  std::mt19937 rng(11);
  TestImage noise = TestImage::solid(16, 16, {0, 0, 0, 255});
  for (uint32_t y = 0; y < 16; ++y) {
    for (uint32_t x = 0; x < 16; ++x) {
      const auto v = static_cast<uint8_t>(rng() % 256);
      noise.set(x, y, {v, static_cast<uint8_t>(255 - v), static_cast<uint8_t>(rng() % 256), 255});
    }
  }
  for (bool transformed : {false, true}) {
    auto desc = [&](int min_filter) {
      QuadSceneDesc d;
      d.subdivisions = 12;
      d.base_color_texture = QuadTexture{noise, 9729, min_filter};
      d.metallic_roughness_texture = QuadTexture{noise, 9729, min_filter};
      if (transformed) {
        d.base_color_texture->transform_scale = std::array<double, 2>{0.5, 0.75};
        d.base_color_texture->transform_offset = std::array<double, 2>{0.25, 0.125};
      }
      return d;
    };
    const Scene mipmapped = load_quad(desc(9987), "mipmapped.gltf");  // LINEAR_MIPMAP_LINEAR
    const Scene level0 = load_quad(desc(9729), "level0.gltf");        // LINEAR: no mips
    for (VkSampleCountFlagBits samples : {VK_SAMPLE_COUNT_1_BIT, VK_SAMPLE_COUNT_4_BIT}) {
      const FloatImage a = render(mipmapped, "blinn_phong", 128, samples).image;
      const FloatImage b = render(level0, "blinn_phong", 128, samples).image;
      EXPECT_LE(max_abs_diff(a, b), 1e-6) << "samples " << samples << (transformed ? ", transformed" : "");
    }
  }
}

// The glTF shading mode at the quad's centre, where N = V = L (light and camera straight on): H = N, so c = 1, F = F0,
// V = 1/4 and D = (n + 2) / (2 pi) F_model(1); with the default light (radiance pi) the pixel is
// (1 - F0)(1 - metallic) base + F0 (n + 2) / 8 F_model(1). roughnessFactor 0.5: alpha = 0.25, n = 2 / alpha^2 - 2 = 30.
// A dielectric keeps its diffuse colour and a 0.04 highlight; a metal has no diffuse and a highlight in its base
// colour, and is dark away from the highlight where the dielectric is not.
TEST_F(TextureRenderTest, GltfShadingIsTheMetallicRoughnessMaterial) {
  FrameOptions no_ambient;
  no_ambient.ambient = 0.0;
  const double n = 30.0;
  for (const char* model : {"blinn_phong", "f_comb", "fast_pow"}) {
    for (double metallic : {0.0, 1.0}) {
      QuadSceneDesc d;
      d.base_color = {0.8, 0.4, 0.2, 1.0};
      d.roughness = 0.5;
      d.metallic = metallic;
      const Scene scene = load_quad(d, "pbr.gltf");
      const Rendered r = render(scene, model, kSize, VK_SAMPLE_COUNT_1_BIT, no_ambient, ShadingMode::gltf);
      ASSERT_EQ(r.plan.shininess[0].n, n);
      for (int c = 0; c < 3; ++c) {
        const double base = d.base_color[static_cast<std::size_t>(c)];
        const double f0 = metallic * base + (1.0 - metallic) * 0.04;
        const double want = (1.0 - f0) * (1.0 - metallic) * base + f0 * (n + 2.0) / 8.0;
        // The centre pixel's V is 0.5 pixel off the axis: c^30 there is 1 - 1e-4.
        EXPECT_NEAR(channel(r.image, kSize / 2, kSize / 2, c), want, 2e-3 * want)
            << model << ", metallic " << metallic << ", channel " << c;
      }
    }
  }
  // Away from a narrow highlight (roughness 0.2: n = 2 / 0.04^2 - 2 = 1248; the quad's corner is ~12 degrees of
  // half-vector angle off, where c^n < 1e-20) only the diffuse is left: a dielectric's (1 - F0) base, a metal's 0.
  for (double metallic : {0.0, 1.0}) {
    QuadSceneDesc d;
    d.base_color = {0.8, 0.4, 0.2, 1.0};
    d.roughness = 0.2;
    d.metallic = metallic;
    const Rendered r =
        render(load_quad(d, "pbr.gltf"), "f_comb", kSize, VK_SAMPLE_COUNT_1_BIT, no_ambient, ShadingMode::gltf);
    const double corner = channel(r.image, 9, 9, 0);
    EXPECT_NEAR(corner, (1.0 - metallic) * 0.96 * 0.8, 0.01) << "metallic " << metallic;
  }
}

// The glTF mode refuses the models that are not a half-vector distribution, naming the way out.
TEST_F(TextureRenderTest, GltfShadingRefusesModelsThatAreNotADistribution) {
  const Scene scene = load_quad(QuadSceneDesc{}, "pbr.gltf");
  for (const char* model : {"phong", "cook_torrance", "low_abc"}) {
    ShadingOptions o;
    o.shading = ShadingMode::gltf;
    o.default_model = *parse_shading_model(model);
    try {
      plan_shading(scene, o);
      ADD_FAILURE() << model << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--shading paper"), std::string::npos) << e.what();
    }
  }
}

// A roughness texture under a model with no per-pixel form (f_comb): the rule decides, and the JSON says which.
TEST_F(TextureRenderTest, PerPixelRuleFallsBackRefusesOrKeepsTheFactor) {
  QuadSceneDesc d;
  d.metallic_roughness_texture = QuadTexture{TestImage::solid(2, 2, {0, 128, 0, 255})};
  const Scene scene = load_quad(d, "rough.gltf");
  ShadingOptions o;
  o.default_model = *parse_shading_model("f_comb");
  o.per_pixel_rule = ShadingOptions::PerPixelRule::fallback;
  o.per_pixel_fallback = *parse_shading_model("f_comb_minimax");
  const ShadingPlan fallback = plan_shading(scene, o);
  EXPECT_EQ(fallback.sets[fallback.material_set[0]].model.name, "f_comb_minimax");
  EXPECT_TRUE(fallback.per_pixel_n[0]);
  EXPECT_EQ(plan_json(scene, fallback)["materials"][0]["model_replaced"], "f_comb");
  o.per_pixel_rule = ShadingOptions::PerPixelRule::factor;
  const ShadingPlan factor = plan_shading(scene, o);
  EXPECT_EQ(factor.sets[factor.material_set[0]].model.name, "f_comb");
  EXPECT_FALSE(factor.per_pixel_n[0]);
  EXPECT_FALSE(plan_json(scene, factor)["materials"][0].contains("model_replaced"));
  o.per_pixel_rule = ShadingOptions::PerPixelRule::refuse;
  EXPECT_THROW(plan_shading(scene, o), InputError);
}

// KHR_materials_unlit and KHR_materials_emissive_strength are implemented; any other extension in extensionsUsed is
// warned once by name and listed in the render JSON. Unlit in the glTF mode: the pixel is the base colour.
TEST_F(TextureRenderTest, ExtensionsUnlitEmissiveStrengthAndTheIgnoredOnes) {
  QuadSceneDesc d;
  d.base_color = {0.6, 0.3, 0.1, 1.0};
  d.emissive = {0.5, 0.0, 0.0};
  QuadScene q = quad_scene(d);
  q.doc.json["extensionsUsed"] = {"KHR_materials_sheen", "KHR_materials_unlit", "KHR_materials_emissive_strength",
                                  "KHR_materials_sheen_x"};
  q.doc.json["materials"][0]["extensions"] = {{"KHR_materials_unlit", nlohmann::json::object()},
                                              {"KHR_materials_emissive_strength", {{"emissiveStrength", 4.0}}}};
  write_quad_scene(dir / "ext.gltf", q);
  const Scene scene = load_scene(dir / "ext.gltf");
  EXPECT_EQ(scene.ignored_extensions, (std::vector<std::string>{"KHR_materials_sheen", "KHR_materials_sheen_x"}));
  EXPECT_NE(std::find(scene.warnings.begin(), scene.warnings.end(),
                      "extension KHR_materials_sheen is not implemented: ignored"),
            scene.warnings.end());
  EXPECT_EQ(scene_json(scene)["ignored_extensions"].size(), 2u);
  ASSERT_EQ(scene.materials.size(), 1u);
  EXPECT_TRUE(scene.materials[0].unlit);
  EXPECT_FLOAT_EQ(scene.materials[0].emissive.r, 2.0f);
  const Rendered r = render(scene, "f_comb", kSize, VK_SAMPLE_COUNT_1_BIT, {}, ShadingMode::gltf);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(channel(r.image, kSize / 2, kSize / 2, c), d.base_color[static_cast<std::size_t>(c)], 1e-6);
  }
  // A bad strength is one line and exit 2 (an InputError).
  q.doc.json["materials"][0]["extensions"]["KHR_materials_emissive_strength"]["emissiveStrength"] = -1.0;
  write_quad_scene(dir / "bad.gltf", q);
  EXPECT_THROW(load_scene(dir / "bad.gltf"), InputError);
}

// --view: the automatic view faces a thin asset's largest face (the quad lies in z = 0: front), the presets look
// along their axes, and every corner of the bounds lands inside the image.
TEST_F(TextureRenderTest, ViewPresetsFaceTheirAxesAndFrameTheBounds) {
  Scene scene = load_quad(QuadSceneDesc{}, "view.gltf");
  scene.camera.reset();
  struct Case {
    ViewPreset preset;
    glm::dvec3 forward;
  };
  for (const Case& c :
       {Case{ViewPreset::automatic, {0, 0, -1}}, Case{ViewPreset::front, {0, 0, -1}}, Case{ViewPreset::back, {0, 0, 1}},
        Case{ViewPreset::right, {-1, 0, 0}}, Case{ViewPreset::left, {1, 0, 0}}, Case{ViewPreset::top, {0, -1, 0}}}) {
    CameraOverrides o;
    o.view = c.preset;
    const View v = make_view(scene, o, 200, 100);
    EXPECT_NEAR(glm::length(v.forward - c.forward), 0.0, 1e-9) << to_string(c.preset);
    const glm::dmat4 vp = v.view_projection();
    for (int k = 0; k < 8; ++k) {
      const Bounds& b = scene.bounds;
      const glm::dvec4 p((k & 1) ? b.max.x : b.min.x, (k & 2) ? b.max.y : b.min.y, (k & 4) ? b.max.z : b.min.z, 1.0);
      const glm::dvec4 q = vp * p;
      EXPECT_LE(std::abs(q.x / q.w), 1.0 + 1e-9) << to_string(c.preset);
      EXPECT_LE(std::abs(q.y / q.w), 1.0 + 1e-9) << to_string(c.preset);
    }
  }
  CameraOverrides quarter;
  quarter.view = ViewPreset::three_quarter;
  EXPECT_NE(make_view(scene, quarter, 64, 64).origin.find("three-quarter"), std::string::npos);
}

// Without lights in the file: the rig (key, fill, back) or the key light alone.
TEST_F(TextureRenderTest, DefaultLightRigLightsEverySide) {
  Scene scene = load_quad(QuadSceneDesc{}, "rig.gltf");
  scene.lights.clear();
  const View view = make_view(scene, {}, 64, 64);
  LightOverrides rig;
  rig.defaults = DefaultLights::rig;
  const FrameLights lit = make_lights(scene, view, rig);
  ASSERT_EQ(lit.lights.size(), 3u);
  EXPECT_EQ(lit.origin, "default light rig");
  double sum = 0.0;
  bool from_behind = false;
  for (const Light& l : lit.lights) {
    sum += l.intensity;
    from_behind = from_behind || glm::dot(-l.direction, view.forward) > 0.5;  // towards the light, away from the eye
  }
  EXPECT_NEAR(sum, 1.75 * kDefaultLightIntensity, 1e-12);
  EXPECT_TRUE(from_behind);
  EXPECT_EQ(make_lights(scene, view, {}).lights.size(), 1u);
}

// BLEND is drawn opaque (README, docs/rendering.md): the plan warns, the render JSON says so, and coverage is 1
// where alpha is 0.25.
TEST_F(TextureRenderTest, BlendIsDrawnOpaqueWithAWarning) {
  QuadSceneDesc d;
  d.base_color = {1.0, 1.0, 1.0, 0.25};
  d.alpha_mode = "BLEND";
  const Scene scene = load_quad(d);
  const Rendered r = render(scene, "blinn_phong", kSize, VK_SAMPLE_COUNT_1_BIT);
  ASSERT_EQ(r.plan.warnings.size(), 1u);
  EXPECT_EQ(r.plan.warnings[0], "material 'quad': alphaMode BLEND is drawn opaque");
  const nlohmann::json j = plan_json(scene, r.plan);
  EXPECT_EQ(j["materials"][0]["alpha_mode"], "BLEND (drawn opaque)");
  EXPECT_EQ(j["warnings"][0], r.plan.warnings[0]);
  EXPECT_EQ(channel(r.image, kSize / 2, kSize / 2, 3), 1.0);
}

TEST_F(TextureRenderTest, EmissiveTextureTimesFactorInSrgb) {
  QuadSceneDesc d;
  d.base_color = {0.0, 0.0, 0.0, 1.0};
  d.roughness = 0.2;
  d.emissive = {1.0, 0.5, 1.0};
  d.emissive_texture = QuadTexture{TestImage::solid(2, 2, {255, 128, 0, 255})};
  const FloatImage img = draw(load_quad(d));
  EXPECT_NEAR(channel(img, kLo, kLo, 0), 1.0, 0.01);
  EXPECT_NEAR(channel(img, kLo, kLo, 1), 0.5 * srgb_to_linear(128.0 / 255.0), 0.01);
  EXPECT_NEAR(channel(img, kLo, kLo, 2), 0.0, 0.01);
}

// COLOR_0 (normalized bytes, linear: no sRGB decode) multiplies the base colour; an untextured material with vertex
// colours goes through the textured shader with the white texture set.
TEST_F(TextureRenderTest, VertexColourMultipliesTheBaseColour) {
  QuadSceneDesc d;
  d.roughness = 0.2;
  d.base_color = {1.0, 1.0, 0.5, 1.0};
  d.vertex_color = std::array<uint8_t, 4>{255, 128, 255, 255};
  const Scene scene = load_quad(d);
  ASSERT_EQ(scene.primitives[0].colors.size(), scene.primitives[0].positions.size());
  EXPECT_FLOAT_EQ(scene.primitives[0].colors[0].g, 128.0f / 255.0f);
  const Rendered r = render(scene, "blinn_phong", kSize, VK_SAMPLE_COUNT_1_BIT);
  EXPECT_EQ(r.plan.variants[0].features, feature::kVertexColor);
  const double ambient = channel(r.image, kLo, kLo, 0) - 1.0;
  EXPECT_NEAR(channel(r.image, kLo, kLo, 1) - ambient * 128.0 / 255.0, 128.0 / 255.0, 0.01);
  EXPECT_NEAR(channel(r.image, kLo, kLo, 2) - ambient * 0.5, 0.5, 0.01);
}

// MASK: the transparent texel's half shows the background (coverage 0), the opaque half the surface; OPAQUE draws
// both.
TEST_F(TextureRenderTest, AlphaMaskCutsOutTransparentTexels) {
  QuadSceneDesc d;
  TestImage img = TestImage::solid(2, 1, {255, 255, 255, 0});
  img.set(1, 0, {255, 255, 255, 255});
  d.base_color_texture = QuadTexture{img};
  d.alpha_mode = "MASK";
  const FloatImage masked = draw(load_quad(d, "mask.gltf"));
  EXPECT_EQ(channel(masked, kLo, kSize / 2, 3), 0.0);
  EXPECT_NEAR(channel(masked, kLo, kSize / 2, 0), 0.02, 1e-6);  // the background
  EXPECT_EQ(channel(masked, kHi, kSize / 2, 3), 1.0);
  EXPECT_GT(channel(masked, kHi, kSize / 2, 0), 0.5);
  d.alpha_mode = "OPAQUE";
  const FloatImage opaque = draw(load_quad(d, "opaque.gltf"));
  EXPECT_EQ(channel(opaque, kLo, kSize / 2, 3), 1.0);
}

TEST_F(TextureRenderTest, SingleSidedBackFacesAreCulled) {
  QuadSceneDesc d;
  d.camera_behind = true;
  const FloatImage culled = draw(load_quad(d, "single.gltf"));
  EXPECT_EQ(channel(culled, kSize / 2, kSize / 2, 3), 0.0);
  d.double_sided = true;
  const FloatImage drawn = draw(load_quad(d, "double.gltf"));
  EXPECT_EQ(channel(drawn, kSize / 2, kSize / 2, 3), 1.0);
}

// Only the feature combinations the draws use become pipelines; untextured materials keep shade.frag.
TEST_F(TextureRenderTest, VariantsAreOnlyWhatTheSceneUses) {
  QuadSceneDesc d;
  const Rendered plain = render(load_quad(d, "plain.gltf"), "f_comb", kSize, VK_SAMPLE_COUNT_1_BIT);
  ASSERT_EQ(plain.plan.variants.size(), 1u);
  EXPECT_EQ(plain.plan.variants[0].features, 0u);
  EXPECT_EQ(plain.plan.variants[0].culling, Culling::back);
  d.base_color_texture = checker();
  d.alpha_mode = "MASK";
  const Rendered tex = render(load_quad(d, "tex.gltf"), "f_comb", kSize, VK_SAMPLE_COUNT_1_BIT);
  ASSERT_EQ(tex.plan.variants.size(), 1u);
  EXPECT_EQ(tex.plan.variants[0].features, feature::kBaseColorTexture | feature::kAlphaMask);
}

// The shared glTF sample Cube (base colour + metallic-roughness textures), when this checkout has it beside it: the
// render must carry the texture's colours, not a white cube.
TEST_F(TextureRenderTest, SharedCubeRendersWithItsTextures) {
  const std::filesystem::path cube = FCOMB_SHARED_CUBE;
  if (!std::filesystem::exists(cube)) GTEST_SKIP() << cube << " is not present";
  const Scene scene = load_scene(cube);
  ASSERT_EQ(scene.images.size(), 2u);
  const TextureImage& base = scene.images[scene.textures[scene.materials[0].base_color_texture->texture].image];
  double tex_mean[3] = {0, 0, 0};
  for (std::size_t i = 0; i < base.rgba.size(); i += 4) {
    for (int c = 0; c < 3; ++c) tex_mean[c] += srgb_to_linear(base.rgba[i + c] / 255.0);
  }
  const FloatImage img = render(scene, "blinn_phong", 128, VK_SAMPLE_COUNT_4_BIT).image;
  double mean[3] = {0, 0, 0};
  double lo = 1e9, hi = -1e9;
  std::size_t covered = 0;
  for (uint32_t y = 0; y < img.height; ++y) {
    for (uint32_t x = 0; x < img.width; ++x) {
      const float* v = img.at(x, y);
      if (v[3] < 1.0f) continue;
      ++covered;
      for (int c = 0; c < 3; ++c) mean[c] += v[c];
      lo = std::min(lo, double{v[1]});
      hi = std::max(hi, double{v[1]});
    }
  }
  ASSERT_GT(covered, 1000u);
  // Not uniform, and the chromaticity of the lit cube follows the texture's (lighting is white, so it scales all
  // channels alike): compare the channel ratios r/g and b/g.
  EXPECT_GT(hi - lo, 0.1);
  const double tr = tex_mean[0] / tex_mean[1], tb = tex_mean[2] / tex_mean[1];
  const double r = mean[0] / mean[1], b = mean[2] / mean[1];
  EXPECT_NEAR(r / tr, 1.0, 0.25) << "texture r/g " << tr << ", render " << r;
  EXPECT_NEAR(b / tb, 1.0, 0.25) << "texture b/g " << tb << ", render " << b;
}

// ---- Without a device: images, limits, mips, samplers.

class TextureLoadTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = std::filesystem::temp_directory_path() /
          ("fcomb_texture_load_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir);
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  // The InputError's message when loading a quad whose first image file holds `bytes` (nullopt: no file).
  std::string load_error(const std::optional<std::vector<uint8_t>>& bytes) {
    QuadSceneDesc d;
    d.base_color_texture = checker();
    d.source = ImageSource::external_file;
    QuadScene s = quad_scene(d);
    if (bytes) {
      s.files[0].second = *bytes;
    } else {
      s.files.clear();
    }
    write_quad_scene(dir / "q.gltf", s);
    try {
      (void)load_scene(dir / "q.gltf");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  std::filesystem::path dir;
};

TEST_F(TextureLoadTest, MissingImageIsAnInputErrorNamingIt) {
  const std::string e = load_error(std::nullopt);
  EXPECT_NE(e.find("image 0 'tex0.png'"), std::string::npos) << e;
  EXPECT_NE(e.find("could not be read"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos);
}

TEST_F(TextureLoadTest, CorruptImageIsAnInputErrorNamingIt) {
  std::vector<uint8_t> png = encode_png(checker().image);
  png.resize(png.size() - 20);  // cut into the image data
  for (std::size_t i = 40; i < png.size(); ++i) png[i] ^= 0x5a;
  const std::string e = load_error(png);
  EXPECT_NE(e.find("image 0 'tex0.png'"), std::string::npos) << e;
  const std::string not_image = load_error(std::vector<uint8_t>{'G', 'I', 'F', '8', '9', 'a', 0, 0});
  EXPECT_NE(not_image.find("not a PNG or JPEG"), std::string::npos) << not_image;
}

// The limits README.md and docs/rendering.md state.
TEST(TextureLimits, AreTheDocumentedOnes) {
  EXPECT_EQ(kMaxTextureSide, 16384u);
  EXPECT_EQ(kMaxTexturePixels, uint64_t{1} << 27);
}

TEST_F(TextureLoadTest, OversizedImageIsRefusedFromItsHeader) {
  const std::string e = load_error(png_header_only(kMaxTextureSide + 1, 4));
  EXPECT_NE(e.find("image 0 'tex0.png'"), std::string::npos) << e;
  EXPECT_NE(e.find("exceeds the limit"), std::string::npos) << e;
  // Within the side limit but over the scene's pixel budget.
  uint64_t budget = 100;
  const std::vector<uint8_t> png = encode_png(TestImage::solid(16, 16, {1, 2, 3, 255}));
  EXPECT_THROW((void)decode_image_bytes(png.data(), png.size(), "x", budget), InputError);
  budget = 256;
  const TextureImage ok = decode_image_bytes(png.data(), png.size(), "x", budget);
  EXPECT_EQ(budget, 0u);
  EXPECT_EQ(ok.rgba[0], 1);
  EXPECT_EQ(ok.rgba[2], 3);
}

TEST(TextureMips, ChainAveragesInLinearLightForSrgb) {
  TextureImage img{"checker", 4, 2, {}, {}};
  for (int i = 0; i < 8; ++i) {
    const uint8_t v = (i % 2) ? 255 : 0;
    img.rgba.insert(img.rgba.end(), {v, v, v, 255});
  }
  const MipChain linear = make_mip_chain(img, false);
  ASSERT_EQ(linear.levels, 3u);  // 4x2, 2x1, 1x1
  EXPECT_EQ(linear.offsets[1], 32u);
  EXPECT_EQ(linear.bytes[linear.offsets[1]], 128);  // (0 + 255) / 2, rounded
  const MipChain srgb = make_mip_chain(img, true);
  // Half of linear 1 encodes to sRGB 188 (0.735); alpha stays linear.
  EXPECT_EQ(srgb.bytes[srgb.offsets[1]], 188);
  EXPECT_EQ(srgb.bytes[srgb.offsets[1] + 3], 255);
  EXPECT_EQ(srgb.bytes.size(), 4u * (8 + 2 + 1));
}

TEST_F(TextureLoadTest, SixteenBitPngDecodesToBothDepths) {
  const std::vector<uint16_t> texels = {0, 257, 32767, 65535, 65535, 129, 1, 0};
  const std::vector<uint8_t> png = encode_png16(2, 1, texels);
  uint64_t budget = 5;  // 2 pixels, counted 3 times
  EXPECT_THROW((void)decode_image_bytes(png.data(), png.size(), "x", budget), InputError);
  budget = 6;
  const TextureImage img = decode_image_bytes(png.data(), png.size(), "x", budget);
  EXPECT_EQ(budget, 0u);
  EXPECT_EQ(img.rgba16, texels);
  EXPECT_EQ(img.rgba, (std::vector<uint8_t>{0, 1, 127, 255, 255, 1, 0, 0}));  // round(v * 255 / 65535)
  const MipChain chain = make_mip_chain16(img);
  ASSERT_EQ(chain.levels, 2u);
  ASSERT_EQ(chain.bytes.size(), 2u * 4 * (2 + 1));
  uint16_t level1[4];
  std::memcpy(level1, chain.bytes.data() + chain.offsets[1], sizeof(level1));
  EXPECT_EQ(level1[0], 32768);  // (0 + 65535) / 2, rounded half up
  EXPECT_EQ(level1[1], 193);    // (257 + 129) / 2
  EXPECT_EQ(level1[2], 16384);
  EXPECT_EQ(level1[3], 32768);
  // An 8-bit PNG has no 16-bit copy.
  const std::vector<uint8_t> png8 = encode_png(checker().image);
  budget = 16;
  EXPECT_TRUE(decode_image_bytes(png8.data(), png8.size(), "y", budget).rgba16.empty());
}

TEST(TextureSamplers, GltfSamplerStateMapsToVulkan) {
  Sampler s;
  s.mag_filter = 9728;
  s.min_filter = 9984;
  s.wrap_s = 33071;
  s.wrap_t = 33648;
  const vk::SamplerDesc d = sampler_desc(s);
  EXPECT_EQ(d.mag_filter, VK_FILTER_NEAREST);
  EXPECT_EQ(d.min_filter, VK_FILTER_NEAREST);
  EXPECT_EQ(d.mipmap_mode, VK_SAMPLER_MIPMAP_MODE_NEAREST);
  EXPECT_EQ(d.address_u, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
  EXPECT_EQ(d.address_v, VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT);
  s.min_filter = 9729;  // LINEAR without mipmaps: level 0 only
  EXPECT_LT(sampler_desc(s).max_lod, 0.5f);
  s.min_filter = 0;  // undefined: trilinear
  EXPECT_EQ(sampler_desc(s).mipmap_mode, VK_SAMPLER_MIPMAP_MODE_LINEAR);
  EXPECT_EQ(sampler_desc(s).max_lod, VK_LOD_CLAMP_NONE);
}

}  // namespace
}  // namespace fcomb::render::test
