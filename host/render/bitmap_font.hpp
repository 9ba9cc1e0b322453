// A built-in 5x7 pixel font for labelling images (contact sheet tiles, heatmap legends), so labels need no font
// file and come out identical everywhere. Covers a-z (upper case drawn as lower case), 0-9 and
// space _ = . , - + : ( ) | / % < > ; anything else draws as '?'.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "render/image_output.hpp"

namespace fcomb::render {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;
inline constexpr int kGlyphAdvance = 6;  // one blank column between glyphs

// Rows top to bottom, bit 4 = leftmost column.
std::array<uint8_t, kGlyphHeight> glyph(char c);

// Width in pixels of `text` drawn at `scale`.
int text_width(std::string_view text, int scale);
// Draws `text` with its top-left corner at (x, y), each font pixel a scale x scale square; clipped to the image.
void draw_text(Rgb8Image& image, int x, int y, std::string_view text, int scale, std::array<uint8_t, 3> color);
// Fills a rectangle (clipped).
void fill_rect(Rgb8Image& image, int x, int y, int w, int h, std::array<uint8_t, 3> color);

}  // namespace fcomb::render
