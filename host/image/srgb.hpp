// The sRGB transfer function (IEC 61966-2-1) and its 8-bit encoding, done on the host so PNG output is identical on
// every device (no dependence on a driver's SRGB format conversion or dithering).
// Kept instead of OpenImageIO's colorconvert("linear", "sRGB"), measured on 1024x768 teapot and robot renders
// (OpenImageIO 2.4.7, best of 7 on a shared 2-core machine): colorconvert took 34 ms on one thread, 34-47 ms on all,
// against 51-85 ms here, but its curve is a fast pow approximation that puts 29 and 132 of the 2.36 million bytes one
// code off the correctly rounded standard curve (1085 on a uniform [0, 1] ramp), and its "sRGB" is whatever $OCIO's
// config says when that is set. PNG bytes stay the exact curve, independent of the environment; the viewer's table
// encoder (srgb_encoder.hpp) gives these same bytes faster than either.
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
