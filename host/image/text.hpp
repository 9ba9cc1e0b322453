// Labels on 8-bit sRGB images (contact sheet tiles, heatmap legends, the viewer's overlay), drawn by OpenImageIO's
// render_text in one TrueType font, DejaVu Sans Mono from Debian's fonts-dejavu-core (tools/setup.sh installs it).
// The font is found at one fixed path (CMake's FCOMB_LABEL_FONT); nothing is bundled and there is no fallback: a
// missing font is an InputError (exit 2, one line naming the package), raised before any rendering work.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "image/image_output.hpp"

namespace fcomb::render {

// The label font's path; throws InputError when the file is not there.
const std::string& label_font();
// The same check for any path (testable): returns `path` as a string or throws InputError.
std::string require_font(const std::filesystem::path& path);

// Width in pixels of `text` in the label font at `size` (pixels per em).
int text_width(std::string_view text, int size);
// Draws `text` with the top of its line at `top` (the baseline is one ascent lower, the same for every text of a
// size, so labels on a row line up) and its left edge at `x`, blended over the image; nothing is drawn outside rows
// [clip_top, clip_bottom) or outside the image.
void draw_text(Rgb8Image& image, int x, int top, std::string_view text, int size, std::array<uint8_t, 3> color,
               int clip_top = 0, int clip_bottom = 1 << 30);
// Fills a rectangle (clipped).
void fill_rect(Rgb8Image& image, int x, int y, int w, int h, std::array<uint8_t, 3> color);

}  // namespace fcomb::render
