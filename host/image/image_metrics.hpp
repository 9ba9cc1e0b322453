// Differences between two renders of the same view, as compare reports them: on the renderer's linear-light RGB
// values as they are, over every pixel and all three channels. Not clamped to [0, 1] and before any exposure or tone
// map (image/tone_mapping.hpp): an approximation's error inside a highlight brighter than 1 is measured, where a
// clamp (what these metrics did before) would see two clipped whites as equal.
#pragma once

#include <optional>

#include "image/float_image.hpp"

namespace fcomb::render {

struct ImageMetrics {
  double max_abs = 0.0;   // max |a - b| over pixels and channels
  double mean_abs = 0.0;  // mean |a - b| over pixels and channels
  double rmse = 0.0;      // sqrt(mean (a - b)^2)
  // 10 log10(1 / MSE) with peak 1 (the radiance of a white diffuse surface under unit light; highlights may exceed
  // it); none (infinite) when the images are equal.
  std::optional<double> psnr_db;
  double pixels_over_1_255 = 0.0;  // fraction of pixels whose largest channel difference exceeds 1/255
};

// Images must have the same size and finite values (std::invalid_argument otherwise).
ImageMetrics compare_images(const FloatImage& a, const FloatImage& b);

// Per pixel: max over RGB of |a - b| on the same linear values (what the heatmap shows).
std::vector<float> max_channel_difference(const FloatImage& a, const FloatImage& b);

}  // namespace fcomb::render
