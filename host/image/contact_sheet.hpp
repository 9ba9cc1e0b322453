// The contact sheet of a comparison: one column per model, the render on top and its error heatmap (with legend)
// below, each tile labelled (image/text.hpp) and placed with OpenImageIO's paste. Tiles are box-filtered down so the
// sheet stays a reasonable size (tile width <= 400 px).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "image/float_image.hpp"
#include "image/image_output.hpp"

namespace fcomb::render {

struct SheetColumn {
  std::string label;                 // "f_comb n=80"
  FloatImage render;                 // linear
  std::optional<Rgb8Image> heatmap;  // none for the reference column
  std::string heatmap_label;         // "vs blinn_phong: max 0.042"
};

Rgb8Image contact_sheet(const std::vector<SheetColumn>& columns, const std::string& title);

// Integer box-filter reductions (factor >= 1), on linear light for renders, on the 8-bit values for heatmaps
// (their colours are a ramp, not light).
FloatImage downscale(const FloatImage& image, uint32_t factor);
Rgb8Image downscale(const Rgb8Image& image, uint32_t factor);

}  // namespace fcomb::render
