#include "render/image_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fcomb::render {
namespace {

double clamp01(float v) { return v > 0.0f ? std::min(double{v}, 1.0) : 0.0; }  // NaN -> 0

void require_same_size(const FloatImage& a, const FloatImage& b) {
  if (a.width != b.width || a.height != b.height) throw std::invalid_argument("images differ in size");
}

}  // namespace

ImageMetrics compare_images(const FloatImage& a, const FloatImage& b) {
  require_same_size(a, b);
  ImageMetrics m;
  const std::size_t pixels = std::size_t{a.width} * a.height;
  double sum = 0.0;
  double sum2 = 0.0;
  std::size_t over = 0;
  for (std::size_t p = 0; p < pixels; ++p) {
    double pixel_max = 0.0;
    for (std::size_t c = 0; c < 3; ++c) {
      const double d = std::abs(clamp01(a.rgba[p * 4 + c]) - clamp01(b.rgba[p * 4 + c]));
      m.max_abs = std::max(m.max_abs, d);
      pixel_max = std::max(pixel_max, d);
      sum += d;
      sum2 += d * d;
    }
    over += pixel_max > 1.0 / 255.0 ? 1 : 0;
  }
  const double n = static_cast<double>(pixels * 3);
  m.mean_abs = sum / n;
  const double mse = sum2 / n;
  m.rmse = std::sqrt(mse);
  if (mse > 0.0) m.psnr_db = 10.0 * std::log10(1.0 / mse);
  m.pixels_over_1_255 = static_cast<double>(over) / static_cast<double>(pixels);
  return m;
}

std::vector<float> max_channel_difference(const FloatImage& a, const FloatImage& b) {
  require_same_size(a, b);
  std::vector<float> out(std::size_t{a.width} * a.height);
  for (std::size_t p = 0; p < out.size(); ++p) {
    double d = 0.0;
    for (std::size_t c = 0; c < 3; ++c) {
      d = std::max(d, std::abs(clamp01(a.rgba[p * 4 + c]) - clamp01(b.rgba[p * 4 + c])));
    }
    out[p] = static_cast<float>(d);
  }
  return out;
}

}  // namespace fcomb::render
