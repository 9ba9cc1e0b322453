// Error heatmaps: a per-pixel difference mapped through a perceptually ordered colour ramp (black - purple - red -
// orange - pale yellow, inferno-like), with a legend strip below the image: the ramp as a bar, "0" at its left end,
// the scale at its right end (differences at or above the scale saturate), and a caption.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "render/image_output.hpp"

namespace fcomb::render {

// t in [0, 1] (clamped) to sRGB 8-bit.
std::array<uint8_t, 3> ramp_color(double t);

// `values` is width x height, row 0 on top; `scale` > 0 maps to the ramp's top.
Rgb8Image heatmap(const std::vector<float>& values, uint32_t width, uint32_t height, double scale,
                  const std::string& caption);

// The legend strip's height for an image `width` pixels wide (the heatmap is this much taller than the render).
uint32_t legend_height(uint32_t width);

// "0.042", "1.5e-05": short, for labels.
std::string short_number(double v);

}  // namespace fcomb::render
