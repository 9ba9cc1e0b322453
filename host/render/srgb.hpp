// The sRGB transfer function (IEC 61966-2-1) and its 8-bit encoding, done on the host so PNG output is identical on
// every device (no dependence on a driver's SRGB format conversion or dithering).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace fcomb::render {

// Linear [0, 1] (clamped first; NaN -> 0) to encoded [0, 1].
inline double srgb_encode(double linear) {
  const double x = linear > 0.0 ? std::min(linear, 1.0) : 0.0;
  return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
}

inline double srgb_decode(double encoded) {
  const double x = encoded > 0.0 ? std::min(encoded, 1.0) : 0.0;
  return x <= 0.04045 ? x / 12.92 : std::pow((x + 0.055) / 1.055, 2.4);
}

// Round to nearest 8-bit code.
inline uint8_t srgb_encode_8bit(float linear) {
  return static_cast<uint8_t>(std::lround(srgb_encode(static_cast<double>(linear)) * 255.0));
}

}  // namespace fcomb::render
