#include "render/heatmap.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "render/bitmap_font.hpp"

namespace fcomb::render {
namespace {

// Five stops sampled from matplotlib's inferno (sRGB).
constexpr std::array<std::array<double, 3>, 5> kStops{
    {{0.0, 0.0, 4.0}, {87.0, 16.0, 110.0}, {188.0, 55.0, 84.0}, {249.0, 142.0, 9.0}, {252.0, 255.0, 164.0}}};

int label_scale(uint32_t width) { return width >= 480 ? 2 : 1; }

}  // namespace

std::array<uint8_t, 3> ramp_color(double t) {
  t = std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : 1.0;
  const double x = t * static_cast<double>(kStops.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(x), kStops.size() - 2);
  const double f = x - static_cast<double>(i);
  std::array<uint8_t, 3> out{};
  for (std::size_t c = 0; c < 3; ++c) {
    out[c] = static_cast<uint8_t>(std::lround(kStops[i][c] + f * (kStops[i + 1][c] - kStops[i][c])));
  }
  return out;
}

uint32_t legend_height(uint32_t width) {
  return static_cast<uint32_t>(12 + 3 * kGlyphHeight * label_scale(width) + 16);
}

std::string short_number(double v) {
  if (v == 0.0) return "0";
  if (std::abs(v) >= 0.001 && std::abs(v) < 1000.0) return fmt::format("{:.3g}", v);
  return fmt::format("{:.2g}", v);
}

Rgb8Image heatmap(const std::vector<float>& values, uint32_t width, uint32_t height, double scale,
                  const std::string& caption) {
  const uint32_t legend = legend_height(width);
  Rgb8Image img{width, height + legend, std::vector<uint8_t>(std::size_t{width} * (height + legend) * 3, 0)};
  for (uint32_t y = 0; y < height; ++y) {
    for (uint32_t x = 0; x < width; ++x) {
      const auto c = ramp_color(values[std::size_t{y} * width + x] / scale);
      std::copy(c.begin(), c.end(), img.at(x, y));
    }
  }
  const int s = label_scale(width);
  const std::array<uint8_t, 3> white{235, 235, 235};
  fill_rect(img, 0, static_cast<int>(height), static_cast<int>(width), static_cast<int>(legend), {32, 32, 32});
  // Bar: 8 px margins, left-to-right ramp.
  const int bar_x = 8;
  const int bar_w = std::max(static_cast<int>(width) - 16, 2);
  const int bar_y = static_cast<int>(height) + 6;
  const int bar_h = 8 + kGlyphHeight * s / 2;
  for (int x = 0; x < bar_w; ++x) {
    fill_rect(img, bar_x + x, bar_y, 1, bar_h, ramp_color(static_cast<double>(x) / (bar_w - 1)));
  }
  const int text_y = bar_y + bar_h + 4;
  draw_text(img, bar_x, text_y, "0", s, white);
  const std::string top = ">=" + short_number(scale);
  draw_text(img, bar_x + bar_w - text_width(top, s), text_y, top, s, white);
  // Caption on its own line: narrow heatmaps have no room beside the end labels.
  draw_text(img, bar_x, text_y + (kGlyphHeight + 3) * s, caption, s, white);
  return img;
}

}  // namespace fcomb::render
