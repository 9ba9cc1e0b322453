// Differences between two renders of the same view, as compare reports them: on linear-light RGB values clamped
// to [0, 1] (the displayable range, before sRGB encoding), over every pixel and all three channels.
#pragma once

#include <optional>

#include "render/float_image.hpp"

namespace fcomb::render {

struct ImageMetrics {
  double max_abs = 0.0;            // max |a - b| over pixels and channels
  double mean_abs = 0.0;           // mean |a - b| over pixels and channels
  double rmse = 0.0;               // sqrt(mean (a - b)^2)
  std::optional<double> psnr_db;   // 10 log10(1 / MSE) with peak 1; none (infinite) when the images are equal
  double pixels_over_1_255 = 0.0;  // fraction of pixels whose largest channel difference exceeds 1/255
};

// Images must have the same size (std::invalid_argument otherwise).
ImageMetrics compare_images(const FloatImage& a, const FloatImage& b);

// Per pixel: max over RGB of |a - b| on the same clamped values (what the heatmap shows).
std::vector<float> max_channel_difference(const FloatImage& a, const FloatImage& b);

}  // namespace fcomb::render
