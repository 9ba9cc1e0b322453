// Writing rendered images through OpenImageIO: PNG as 8-bit sRGB, EXR as 32-bit float linear (the format from
// the output's extension, image_format_for). The writers write one given file; making a run's outputs appear
// whole and together is the caller's (io::StagedOutputs).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include "io/input_failure.hpp"
#include "image/float_image.hpp"
#include "image/srgb.hpp"

namespace fcomb::render {

// A file that cannot be written (unknown extension, unwritable folder, full disk): bad input for the CLI, exit 2.
class ImageWriteError : public io::InputFailure {
 public:
  using io::InputFailure::InputFailure;
};

enum class ImageFormat { png, exr };

// From the extension (.png / .exr, case-insensitive); throws ImageWriteError otherwise.
ImageFormat image_format_for(const std::filesystem::path& path);

// RGB only (the background is already composited in); alpha is not written. Written straight to `file`, in
// `format` whatever the file's name: the caller writes to a staged temporary and renames it into place with the
// run's other outputs (io::StagedOutputs), which is what keeps a failed run from leaving a half image. A failed
// encode removes what it began and throws ImageWriteError; NaN or infinity is refused before anything is written.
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
void write_png_to(const std::filesystem::path& file, const Rgb8Image& image);  // straight to file, as write_image_to
// The file's bytes, encoded in memory (for io::StagedOutputs, which writes and checks them). encode_image refuses
// NaN or infinity.
std::string encode_png(const Rgb8Image& image);
std::string encode_image(ImageFormat format, const FloatImage& image);

}  // namespace fcomb::render
