// The on-screen text (model, n, frame time), drawn with the label font (image/text.hpp) into the 8-bit sRGB frame
// after encoding, so the shaded pixels outside the band are exactly `fcomb render`'s PNG bytes.
// OpenImageIO's render_text costs about 2.5 ms for the two lines (shared 2-core machine; the 5x7 bitmap font it
// replaced took 0.005 ms), beside 21-33 ms for the table sRGB encode of a 1024x768 frame and the render itself
// (about 500 ms on lavapipe): one font everywhere is worth that.
#pragma once

#include <string>
#include <vector>

#include "image/image_output.hpp"

namespace fcomb::view {

inline constexpr int kOverlayTextSize = 14;    // pixels per em
inline constexpr int kOverlayLineHeight = 14;  // the em: ascenders to descenders
inline constexpr int kOverlayPadding = 4;
// Everything the overlay touches lies in the top band of this many rows (two text lines): screenshot comparisons
// leave it out, and the text is clipped to it.
inline constexpr int kOverlayLines = 2;
inline constexpr int kOverlayBandHeight = kOverlayPadding + kOverlayLines * (kOverlayLineHeight + kOverlayPadding);
static_assert(kOverlayBandHeight == 40, "tests/view/view_test.sh leaves out a 40-row band");

// Draws `lines` (at most kOverlayLines) top-left on a dark box, clipped to the image and the band.
void draw_overlay(render::Rgb8Image& image, const std::vector<std::string>& lines);

}  // namespace fcomb::view
