#include "image/contact_sheet.hpp"

#include <algorithm>

#include <OpenImageIO/imagebufalgo.h>

#include "image/oiio_view.hpp"
#include "image/text.hpp"

namespace fcomb::render {
namespace {

constexpr uint32_t kMaxTileWidth = 400;
constexpr int kMargin = 8;
constexpr int kTextSize = 16;     // pixels per em
constexpr int kLabelHeight = 22;  // the 5x7 bitmap font's row at scale 2 (14 + 8) this replaced: same layout
const std::array<uint8_t, 3> kBackground{24, 24, 24};
const std::array<uint8_t, 3> kText{235, 235, 235};

void blit(Rgb8Image& dst, const Rgb8Image& src, int x0, int y0) {
  OIIO::ImageBuf to = oiio_view(dst);
  OIIO::ImageBufAlgo::paste(to, x0, y0, 0, 0, oiio_read_view(src));
}

// Shortens a label to the tile width, ".." marking the cut.
std::string fit(const std::string& text, int width) {
  if (text_width(text, kTextSize) <= width) return text;
  for (std::size_t n = text.size(); n-- > 1;) {
    std::string cut = text.substr(0, n) + "..";
    if (text_width(cut, kTextSize) <= width) return cut;
  }
  return text.substr(0, 1);
}

}  // namespace

FloatImage downscale(const FloatImage& image, uint32_t factor) {
  if (factor <= 1) return image;
  FloatImage out(std::max(image.width / factor, 1u), std::max(image.height / factor, 1u));
  for (uint32_t y = 0; y < out.height; ++y) {
    for (uint32_t x = 0; x < out.width; ++x) {
      float* o = out.at(x, y);
      for (uint32_t j = 0; j < factor; ++j) {
        for (uint32_t i = 0; i < factor; ++i) {
          const uint32_t sx = std::min(x * factor + i, image.width - 1);
          const uint32_t sy = std::min(y * factor + j, image.height - 1);
          for (int c = 0; c < 4; ++c) o[c] += image.at(sx, sy)[c];
        }
      }
      for (int c = 0; c < 4; ++c) o[c] /= static_cast<float>(factor * factor);
    }
  }
  return out;
}

Rgb8Image downscale(const Rgb8Image& image, uint32_t factor) {
  if (factor <= 1) return image;
  Rgb8Image out{std::max(image.width / factor, 1u), std::max(image.height / factor, 1u), {}};
  out.rgb.resize(std::size_t{out.width} * out.height * 3);
  for (uint32_t y = 0; y < out.height; ++y) {
    for (uint32_t x = 0; x < out.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        uint32_t sum = 0;
        for (uint32_t j = 0; j < factor; ++j) {
          for (uint32_t i = 0; i < factor; ++i) {
            sum += image.at(std::min(x * factor + i, image.width - 1), std::min(y * factor + j, image.height - 1))[c];
          }
        }
        out.at(x, y)[c] = static_cast<uint8_t>((sum + factor * factor / 2) / (factor * factor));
      }
    }
  }
  return out;
}

Rgb8Image contact_sheet(const std::vector<SheetColumn>& columns, const std::string& title) {
  if (columns.empty()) return {};
  const uint32_t width = columns.front().render.width;
  const uint32_t factor = (width + kMaxTileWidth - 1) / kMaxTileWidth;
  std::vector<Rgb8Image> renders;
  std::vector<std::optional<Rgb8Image>> heatmaps;
  for (const SheetColumn& c : columns) {
    renders.push_back(to_srgb8(downscale(c.render, factor)));
    heatmaps.push_back(c.heatmap ? std::optional<Rgb8Image>(downscale(*c.heatmap, factor)) : std::nullopt);
  }
  const int tile_w = static_cast<int>(renders.front().width);
  const int render_h = static_cast<int>(renders.front().height);
  int heat_h = 0;
  for (const auto& h : heatmaps) heat_h = std::max(heat_h, h ? static_cast<int>(h->height) : 0);
  const int n = static_cast<int>(columns.size());
  const int title_h = kLabelHeight + kMargin;
  const int sheet_w = std::max(kMargin + n * (tile_w + kMargin), text_width(title, kTextSize) + 2 * kMargin);
  const int sheet_h =
      title_h + (kLabelHeight + render_h + kMargin) + (heat_h > 0 ? kLabelHeight + heat_h + kMargin : 0);
  Rgb8Image sheet{static_cast<uint32_t>(sheet_w), static_cast<uint32_t>(sheet_h),
                  std::vector<uint8_t>(std::size_t(sheet_w) * std::size_t(sheet_h) * 3)};
  fill_rect(sheet, 0, 0, sheet_w, sheet_h, kBackground);
  draw_text(sheet, kMargin, kMargin, title, kTextSize, kText);
  for (int i = 0; i < n; ++i) {
    const int x = kMargin + i * (tile_w + kMargin);
    int y = title_h;
    draw_text(sheet, x, y + 2, fit(columns[static_cast<std::size_t>(i)].label, tile_w), kTextSize, kText);
    y += kLabelHeight;
    blit(sheet, renders[static_cast<std::size_t>(i)], x, y);
    y += render_h + kMargin;
    const auto& h = heatmaps[static_cast<std::size_t>(i)];
    if (h) {
      draw_text(sheet, x, y + 2, fit(columns[static_cast<std::size_t>(i)].heatmap_label, tile_w), kTextSize, kText);
      blit(sheet, *h, x, y + kLabelHeight);
    } else if (heat_h > 0) {
      draw_text(sheet, x, y + 2, "reference", kTextSize, kText);
    }
  }
  return sheet;
}

}  // namespace fcomb::render
