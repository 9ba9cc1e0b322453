// Error heatmaps: a per-pixel difference mapped through matplotlib's inferno colour map (OpenImageIO's color_map,
// which holds it as linear-light knots; encoded to 8-bit sRGB here), with a legend strip below the image: the map as
// a bar, "0" at its left end, the scale at its right end (differences at or above the scale saturate), and a
// caption.
#pragma once

#include <string>
#include <vector>

#include "image/image_output.hpp"

namespace fcomb::render {

// `values` is width x height, row 0 on top; `scale` > 0 maps to the map's top. Non-finite values saturate.
Rgb8Image heatmap(const std::vector<float>& values, uint32_t width, uint32_t height, double scale,
                  const std::string& caption);

// The legend strip's height for an image `width` pixels wide (the heatmap is this much taller than the render).
uint32_t legend_height(uint32_t width);

// "0.042", "1.5e-05": short, for labels.
std::string short_number(double v);

}  // namespace fcomb::render
