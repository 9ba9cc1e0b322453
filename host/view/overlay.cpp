#include "view/overlay.hpp"

#include <algorithm>

#include "image/text.hpp"

namespace fcomb::view {

void draw_overlay(render::Rgb8Image& image, const std::vector<std::string>& lines) {
  const std::size_t count = std::min<std::size_t>(lines.size(), kOverlayLines);
  int width = 0;
  for (std::size_t i = 0; i < count; ++i) width = std::max(width, render::text_width(lines[i], kOverlayTextSize));
  const int line_height = kOverlayLineHeight + kOverlayPadding;
  render::fill_rect(image, 0, 0, width + 2 * kOverlayPadding, kOverlayPadding + static_cast<int>(count) * line_height,
                    {0, 0, 0});
  for (std::size_t i = 0; i < count; ++i) {
    render::draw_text(image, kOverlayPadding, kOverlayPadding + static_cast<int>(i) * line_height, lines[i],
                      kOverlayTextSize, {255, 255, 255}, 0, kOverlayBandHeight);
  }
}

}  // namespace fcomb::view
