#include "image/heatmap.hpp"

#include <algorithm>
#include <cmath>

#include <OpenImageIO/imagebufalgo.h>
#include <fmt/format.h>

#include "image/oiio_view.hpp"
#include "image/srgb.hpp"
#include "image/text.hpp"

namespace fcomb::render {
namespace {

// Label text size (pixels per em) and line height; narrow heatmaps get the small size. The line heights are the
// 5x7 bitmap font's (7 and 14 rows) this replaced, so the legend keeps its layout.
int text_size_for(uint32_t width) { return width >= 480 ? 16 : 9; }
int line_height_for(uint32_t width) { return width >= 480 ? 14 : 7; }

// t (one channel, row-major w x h) through inferno into `dst` at (x, y). OpenImageIO's knots are linear light;
// they are encoded with srgb.hpp's exact curve rather than colorconvert, whose "sRGB" follows $OCIO when that is set
// and rounds about 0.05% of values one code off the standard curve (see srgb.hpp): heatmap PNGs stay the same bytes
// everywhere.
void paste_inferno(OIIO::ImageBuf& dst, int x, int y, std::vector<float>& t, int w, int h) {
  for (float& v : t) v = std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 1.0f;
  const OIIO::ImageBuf src(OIIO::ImageSpec(w, h, 1, OIIO::TypeDesc::FLOAT), t.data());
  const OIIO::ImageBuf linear = OIIO::ImageBufAlgo::color_map(src, 0, "inferno");
  std::vector<float> rgb(t.size() * 3);
  linear.get_pixels(linear.roi(), OIIO::TypeDesc::FLOAT, rgb.data());
  Rgb8Image tile{static_cast<uint32_t>(w), static_cast<uint32_t>(h), std::vector<uint8_t>(rgb.size())};
  std::transform(rgb.begin(), rgb.end(), tile.rgb.begin(), srgb_encode_8bit);
  OIIO::ImageBufAlgo::paste(dst, x, y, 0, 0, oiio_read_view(tile));
}

}  // namespace

uint32_t legend_height(uint32_t width) { return static_cast<uint32_t>(12 + 3 * line_height_for(width) + 16); }

std::string short_number(double v) {
  if (v == 0.0) return "0";
  if (std::abs(v) >= 0.001 && std::abs(v) < 1000.0) return fmt::format("{:.3g}", v);
  return fmt::format("{:.2g}", v);
}

Rgb8Image heatmap(const std::vector<float>& values, uint32_t width, uint32_t height, double scale,
                  const std::string& caption) {
  const uint32_t legend = legend_height(width);
  Rgb8Image img{width, height + legend, std::vector<uint8_t>(std::size_t{width} * (height + legend) * 3, 0)};
  OIIO::ImageBuf buf = oiio_view(img);
  std::vector<float> t(values.size());
  std::transform(values.begin(), values.end(), t.begin(),
                 [scale](float v) { return static_cast<float>(static_cast<double>(v) / scale); });
  paste_inferno(buf, 0, 0, t, static_cast<int>(width), static_cast<int>(height));

  const int size = text_size_for(width);
  const int line = line_height_for(width);
  const std::array<uint8_t, 3> white{235, 235, 235};
  fill_rect(img, 0, static_cast<int>(height), static_cast<int>(width), static_cast<int>(legend), {32, 32, 32});
  // Bar: 8 px margins, left-to-right ramp.
  const int bar_x = 8;
  const int bar_w = std::max(static_cast<int>(width) - 16, 2);
  const int bar_y = static_cast<int>(height) + 6;
  const int bar_h = 8 + line / 2;
  std::vector<float> bar(static_cast<std::size_t>(bar_w) * static_cast<std::size_t>(bar_h));
  for (std::size_t i = 0; i < bar.size(); ++i) {
    bar[i] = static_cast<float>(static_cast<double>(i % static_cast<std::size_t>(bar_w)) / (bar_w - 1));
  }
  paste_inferno(buf, bar_x, bar_y, bar, bar_w, bar_h);
  const int text_y = bar_y + bar_h + 4;
  draw_text(img, bar_x, text_y, "0", size, white);
  const std::string top = ">=" + short_number(scale);
  draw_text(img, bar_x + bar_w - text_width(top, size), text_y, top, size, white);
  // Caption on its own line: narrow heatmaps have no room beside the end labels.
  draw_text(img, bar_x, text_y + line + 3 * line / 7, caption, size, white);
  return img;
}

}  // namespace fcomb::render
