// Writing rendered images through OpenImageIO: PNG as 8-bit sRGB, EXR as 32-bit float linear, chosen by the
// extension. Written to a temporary file beside the target and renamed into place, so a failed or interrupted
// write never leaves a half image; an image with NaN or infinity is refused before anything is written.
#pragma once

#include <filesystem>
#include <stdexcept>

#include "render/float_image.hpp"
#include "render/srgb.hpp"

namespace fcomb::render {

// A file that cannot be written (unknown extension, unwritable folder, full disk): bad input for the CLI, exit 2.
class ImageWriteError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class ImageFormat { png, exr };

// From the extension (.png / .exr, case-insensitive); throws ImageWriteError otherwise.
ImageFormat image_format_for(const std::filesystem::path& path);

// RGB only (the background is already composited in); alpha is not written.
void write_image(const std::filesystem::path& path, const FloatImage& image);

// The same encoding written straight to `file` (no temporary, no rename), in `format` whatever file's name: for a
// caller that stages several outputs and renames them together (cli::StagedOutputs).
void write_image_to(const std::filesystem::path& file, ImageFormat format, const FloatImage& image);

// 8-bit sRGB RGB bytes (rows top first), the PNG's pixel data; also what the contact sheet draws on.
struct Rgb8Image {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> rgb;
    uint8_t* at(uint32_t x, uint32_t y) { return &rgb[(std::size_t{y} * width + x) * 3]; }
    const uint8_t* at(uint32_t x, uint32_t y) const { return &rgb[(std::size_t{y} * width + x) * 3]; }
};
Rgb8Image to_srgb8(const FloatImage& image);
void write_png(const std::filesystem::path& path, const Rgb8Image& image);
void write_png_to(const std::filesystem::path& file, const Rgb8Image& image);  // straight to file, as write_image_to

}  // namespace fcomb::render
