// A linear-light RGBA float image as read back from the renderer: row 0 is the top row, 4 floats per pixel.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace fcomb::render {

struct FloatImage {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<float> rgba;  // width * height * 4

  FloatImage() = default;
  FloatImage(uint32_t w, uint32_t h, float fill = 0.0f) : width(w), height(h), rgba(std::size_t{w} * h * 4, fill) {}

  float* at(uint32_t x, uint32_t y) { return &rgba[(std::size_t{y} * width + x) * 4]; }
  const float* at(uint32_t x, uint32_t y) const { return &rgba[(std::size_t{y} * width + x) * 4]; }

  std::size_t non_finite_count() const {
    std::size_t n = 0;
    for (float v : rgba) n += std::isfinite(v) ? 0 : 1;
    return n;
  }
};

}  // namespace fcomb::render
