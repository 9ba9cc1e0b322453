// Exposure and tone mapping: what turns the renderer's linear radiance into the [0, 1] values the 8-bit sRGB
// encoder takes. Applied on the host, to the PNG images of `render` and `compare` and to the viewer's frames, just
// before the shared sRGB encoding; the GPU passes, the EXR output and every metric and heatmap keep the linear
// values (docs/rendering.md, "Exposure and tone mapping").
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

#include "image/float_image.hpp"

namespace fcomb::render {

enum class ToneMap { none, pbr_neutral };

// The default keeps the bundled scenes and a white box under the default light from clipping: with `none` they clip
// 0.018-0.77 % and 22.5 % of their pixels at 512x384 (docs/rendering.md section 4, held by
// tests/render/clipping_test.sh).
inline constexpr ToneMap kDefaultToneMap = ToneMap::pbr_neutral;
// |EV| beyond this is a mistake, not a look: 2^20 is a millionfold, and it keeps every exposed radiance finite
// in float (kMaxRadiance 1e9 times 2^20 is about 1e15).
inline constexpr double kMaxExposureStops = 20.0;

// "none", "pbr-neutral" (the command-line spelling).
std::optional<ToneMap> parse_tone_map(std::string_view name);
const char* to_string(ToneMap t);
std::string tone_map_names();  // "none, pbr-neutral"

// The Khronos PBR Neutral tone mapper, implemented from the equations of its specification (KhronosGroup/ToneMapping,
// PBR_Neutral/README.md, section "PBR Neutral Specification", as read at commit 1247af5d; constants F90 = 0.04,
// Ks = 0.8 - F90, Kd = 0.15). Domain: non-negative linear Rec. 709 RGB; negative channels are taken as 0.
// Result in [0, 1): below the start of compression (peak of the offset colour <= Ks = 0.76) it is the input minus
// the offset f (f = x - x^2 / (4 F90) for x = min channel <= 2 F90, else F90), so not the identity: colours with
// every channel in [0.08, 0.8] come out F90 = 0.04 darker; above, the peak is compressed towards 1 and the colour
// desaturated towards white, with no hue shift. Double precision throughout.
glm::dvec3 pbr_neutral(const glm::dvec3& linear);

struct DisplayTransform {
  double exposure_ev = 0.0;  // radiance times 2^exposure_ev, before the tone map
  ToneMap tone_map = kDefaultToneMap;
  double scale() const;
  bool is_identity() const { return exposure_ev == 0.0 && tone_map == ToneMap::none; }
};

// The image for display, and what the transform did to it.
struct DisplayImage {
  FloatImage image;                // RGB transformed, alpha as given
  std::size_t clipped = 0;         // pixels with any channel > 1 after the transform: what the 8-bit encoding clips
  std::size_t exposed_over_1 = 0;  // pixels with any channel > 1 after exposure, before the tone map
  double clipped_fraction() const;
  double exposed_over_1_fraction() const;
};

// Applies exposure then the tone map to every pixel's RGB (computed in double, stored as float). With the identity
// transform the values are copied bit for bit, so PNGs equal those written before the transform existed.
DisplayImage apply_display_transform(const FloatImage& linear, const DisplayTransform& transform);

// Pixels with any RGB channel > 1 (alpha ignored); NaN is not > 1.
std::size_t count_pixels_over_1(const FloatImage& image);

}  // namespace fcomb::render
