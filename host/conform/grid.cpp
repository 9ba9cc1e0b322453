#include "conform/grid.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace fcomb::conform {

Grid make_grid(std::size_t cosine_count, std::size_t shininess_count) {
  constexpr std::size_t kMaxPairs = std::size_t{1} << 26;
  if (cosine_count < 2 || shininess_count < 2) throw std::invalid_argument("conformance grid needs >= 2 cosines and n");
  if (cosine_count > kMaxPairs / shininess_count) {
    throw std::invalid_argument(fmt::format("conformance grid of {} x {} is over 2^26 pairs", cosine_count, shininess_count));
  }
  Grid g;
  const std::size_t by_angle = cosine_count / 2, by_t = cosine_count - by_angle;
  for (std::size_t i = 0; i < by_angle; ++i) {
    g.cosines.push_back(static_cast<float>(std::cos(0.5 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(by_angle - 1))));
  }
  for (std::size_t i = 0; i < by_t; ++i) {
    const double t = std::pow(10.0, -7.0 + 7.0 * static_cast<double>(i) / static_cast<double>(by_t - 1));
    g.cosines.push_back(static_cast<float>(1.0 - t));
  }
  g.hard_cosines_begin = g.cosines.size();
  const float inf = std::numeric_limits<float>::infinity();
  for (float c : {-1.0f, -0.0f, 0.0f, std::numeric_limits<float>::denorm_min(), std::nextafter(1.0f, 0.0f), 1.0f,
                  std::nextafter(1.0f, 2.0f), 1.001f, std::numeric_limits<float>::quiet_NaN(), inf, -inf}) {
    g.cosines.push_back(c);
  }
  for (std::size_t i = 0; i < shininess_count; ++i) {
    g.shininess.push_back(static_cast<float>(std::pow(10.0, 4.0 * static_cast<double>(i) / static_cast<double>(shininess_count - 1))));
  }
  g.hard_shininess_begin = g.shininess.size();
  for (float n : {1.0f, std::nextafter(5.0f, 0.0f), 5.0f, 31.999f, 32.0f, 99.999f, 100.0f, 256.0f, 257.0f, 1000.0f,
                  10000.0f}) {
    g.shininess.push_back(n);
  }
  return g;
}

}  // namespace fcomb::conform
