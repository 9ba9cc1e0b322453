#include "image/tone_mapping.hpp"

#include <algorithm>
#include <cmath>

namespace fcomb::render {
namespace {

// The specification's names (PBR_Neutral/README.md): F90, the Fresnel reflectance at normal incidence of an
// IoR 1.5 dielectric, is taken off every colour so that a base colour lit by unit white comes out as itself; Ks is
// where the highlight compression starts; Kd sets how fast compressed highlights desaturate.
constexpr double kF90 = 0.04;
constexpr double kKs = 0.8 - kF90;
constexpr double kKd = 0.15;

double max3(const glm::dvec3& c) { return std::max(c.r, std::max(c.g, c.b)); }
double min3(const glm::dvec3& c) { return std::min(c.r, std::min(c.g, c.b)); }

}  // namespace

std::optional<ToneMap> parse_tone_map(std::string_view name) {
  if (name == "none") return ToneMap::none;
  if (name == "pbr-neutral") return ToneMap::pbr_neutral;
  return std::nullopt;
}

const char* to_string(ToneMap t) {
  switch (t) {
    case ToneMap::none: return "none";
    case ToneMap::pbr_neutral: return "pbr-neutral";
  }
  return "?";
}

std::string tone_map_names() { return "none, pbr-neutral"; }

glm::dvec3 pbr_neutral(const glm::dvec3& linear) {
  const glm::dvec3 in = glm::max(linear, glm::dvec3(0.0));
  const double x = min3(in);
  // The toe: the offset grows from 0 (at black) to F90 at x = 2 F90 with zero slope there, so the curve stays C1.
  const double offset = x <= 2.0 * kF90 ? x - x * x / (4.0 * kF90) : kF90;
  const glm::dvec3 c = in - offset;
  const double peak = max3(c);
  if (peak <= kKs) return c;
  // The peak is mapped through a hyperbola that meets the line y = p at p = Ks with slope 1 and tends to 1.
  const double d = 1.0 - kKs;
  const double new_peak = 1.0 - d * d / (peak + 1.0 - 2.0 * kKs);
  // The more the peak was compressed, the more the colour moves towards white of the new peak's level.
  const double keep = 1.0 / (kKd * (peak - new_peak) + 1.0);
  return c * (new_peak / peak) * keep + glm::dvec3(new_peak) * (1.0 - keep);
}

double DisplayTransform::scale() const { return std::exp2(exposure_ev); }

double DisplayImage::clipped_fraction() const {
  const double pixels = static_cast<double>(image.width) * image.height;
  return pixels > 0.0 ? static_cast<double>(clipped) / pixels : 0.0;
}

double DisplayImage::exposed_over_1_fraction() const {
  const double pixels = static_cast<double>(image.width) * image.height;
  return pixels > 0.0 ? static_cast<double>(exposed_over_1) / pixels : 0.0;
}

std::size_t count_pixels_over_1(const FloatImage& image) {
  std::size_t n = 0;
  for (std::size_t i = 0, pixels = std::size_t{image.width} * image.height; i < pixels; ++i) {
    const float* p = &image.rgba[i * 4];
    n += (p[0] > 1.0f || p[1] > 1.0f || p[2] > 1.0f) ? 1 : 0;
  }
  return n;
}

DisplayImage apply_display_transform(const FloatImage& linear, const DisplayTransform& transform) {
  DisplayImage out{linear, 0, 0};
  if (transform.is_identity()) {
    out.exposed_over_1 = out.clipped = count_pixels_over_1(out.image);
    return out;
  }
  const double scale = transform.scale();
  for (std::size_t i = 0, pixels = std::size_t{linear.width} * linear.height; i < pixels; ++i) {
    float* p = &out.image.rgba[i * 4];
    glm::dvec3 c = glm::dvec3(p[0], p[1], p[2]) * scale;
    out.exposed_over_1 += max3(c) > 1.0 ? 1 : 0;
    if (transform.tone_map == ToneMap::pbr_neutral) c = pbr_neutral(c);
    for (int k = 0; k < 3; ++k) p[k] = static_cast<float>(c[k]);
  }
  out.clipped = count_pixels_over_1(out.image);
  return out;
}

}  // namespace fcomb::render
