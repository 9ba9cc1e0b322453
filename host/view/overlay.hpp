// The on-screen text (model, n, frame time), drawn with the project's 5x7 bitmap font into the 8-bit sRGB frame
// after encoding, so the shaded pixels outside the band are exactly `fcomb render`'s PNG bytes.
#pragma once

#include <string>
#include <vector>

#include "render/image_output.hpp"

namespace fcomb::view {

inline constexpr int kOverlayScale = 2;  // font pixels are 2 x 2 screen pixels
inline constexpr int kOverlayPadding = 4;
// Everything the overlay touches lies in the top band of this many rows (two text lines): screenshot comparisons
// leave it out.
inline constexpr int kOverlayLines = 2;
inline constexpr int kOverlayBandHeight =
    kOverlayPadding + kOverlayLines * (7 * kOverlayScale + kOverlayPadding);  // 40

// Draws `lines` (at most kOverlayLines) top-left on a dark box, clipped to the image.
void draw_overlay(render::Rgb8Image& image, const std::vector<std::string>& lines);

}  // namespace fcomb::view
