#include "image/text.hpp"

#include <algorithm>
#include <map>
#include <mutex>

#include <OpenImageIO/imagebufalgo.h>
#include <fmt/format.h>

#include "io/input_failure.hpp"
#include "image/oiio_view.hpp"

#ifndef FCOMB_LABEL_FONT
#error "FCOMB_LABEL_FONT (the label font's path) is set by host/CMakeLists.txt"
#endif

namespace fcomb::render {
namespace {

std::array<float, 3> unit_color(std::array<uint8_t, 3> c) {
  return {static_cast<float>(c[0]) / 255.0f, static_cast<float>(c[1]) / 255.0f, static_cast<float>(c[2]) / 255.0f};
}

// Top of the line to baseline: the font's tallest ascender and accent-free capitals, measured once per size.
int ascent(int size) {
  static std::mutex mutex;
  static std::map<int, int> cache;
  const std::lock_guard lock(mutex);
  auto it = cache.find(size);
  if (it == cache.end()) {
    const OIIO::ROI box = OIIO::ImageBufAlgo::text_size("Mbdfhkl|", size, label_font());
    it = cache.emplace(size, box.defined() ? -box.ybegin : size).first;
  }
  return it->second;
}

}  // namespace

std::string require_font(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw io::InputFailure(
        fmt::format("label font {} is missing (Debian package fonts-dejavu-core; tools/setup.sh)", path.string()));
  }
  return path.string();
}

const std::string& label_font() {
  static const std::string path = require_font(FCOMB_LABEL_FONT);
  return path;
}

int text_width(std::string_view text, int size) {
  if (text.empty()) return 0;
  const OIIO::ROI box = OIIO::ImageBufAlgo::text_size(text, size, label_font());
  return box.defined() ? box.xend : 0;
}

void draw_text(Rgb8Image& image, int x, int top, std::string_view text, int size, std::array<uint8_t, 3> color,
               int clip_top, int clip_bottom) {
  const int y0 = std::max(clip_top, 0), y1 = std::min(clip_bottom, static_cast<int>(image.height));
  if (text.empty() || y1 <= y0) return;
  // render_text does not clip to its ROI argument: draw into a view of just rows [y0, y1), origin kept.
  OIIO::ImageSpec rows(static_cast<int>(image.width), y1 - y0, 3, OIIO::TypeDesc::UINT8);
  rows.y = y0;
  OIIO::ImageBuf band(rows, image.at(0, static_cast<uint32_t>(y0)));
  OIIO::ImageBufAlgo::render_text(band, x, top + ascent(size), text, size, label_font(), unit_color(color),
                                  OIIO::ImageBufAlgo::TextAlignX::Left, OIIO::ImageBufAlgo::TextAlignY::Baseline, 0, {},
                                  1);
}

void fill_rect(Rgb8Image& image, int x, int y, int w, int h, std::array<uint8_t, 3> color) {
  OIIO::ImageBuf buf = oiio_view(image);
  const OIIO::ROI rect = OIIO::roi_intersection(OIIO::ROI(x, x + w, y, y + h, 0, 1, 0, 3), buf.roi());
  if (!rect.defined() || rect.npixels() == 0) return;
  const auto c = unit_color(color);
  OIIO::ImageBufAlgo::fill(buf, c, rect, 1);
}

}  // namespace fcomb::render
