#include "image/image_output.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <string>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

namespace fcomb::render {
namespace {

OIIO::ImageSpec png_spec(const Rgb8Image& image) {
  OIIO::ImageSpec spec(static_cast<int>(image.width), static_cast<int>(image.height), 3, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", "sRGB");
  return spec;
}

// Encodes `pixels` (type, channels) in memory by format name, so that the bytes reach the disk through one
// checked write (io::StagedOutputs, or write_checked below): OpenImageIO's file writers do not report every
// failed write (a full disk left a truncated PNG behind an exit 0).
std::string encode(const char* format, const OIIO::ImageSpec& spec, const void* pixels) {
  auto out = OIIO::ImageOutput::create(format);
  if (!out) throw ImageWriteError(fmt::format("OpenImageIO has no {} writer: {}", format, OIIO::geterror()));
  if (!out->supports("ioproxy"))
    throw ImageWriteError(fmt::format("OpenImageIO's {} writer cannot write to memory", format));
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput proxy(bytes);
  const bool ok = out->set_ioproxy(&proxy) && out->open("memory." + std::string(format), spec) &&
                  out->write_image(spec.format, pixels) && out->close();
  if (!ok) {
    const std::string why = out->geterror();
    throw ImageWriteError(fmt::format("cannot encode {}: {}", format, why.empty() ? "encoder failed" : why));
  }
  return std::string(bytes.begin(), bytes.end());
}

void write_checked(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) {
    std::error_code ec;
    std::filesystem::remove(file, ec);
    throw ImageWriteError(fmt::format("cannot write {}", file.string()));
  }
}

}  // namespace

ImageFormat image_format_for(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".png") return ImageFormat::png;
  if (ext == ".exr") return ImageFormat::exr;
  throw ImageWriteError(fmt::format("output {} must end in .png or .exr", path.string()));
}

Rgb8Image to_srgb8(const FloatImage& image) {
  Rgb8Image out{image.width, image.height, std::vector<uint8_t>(std::size_t{image.width} * image.height * 3)};
  for (std::size_t i = 0, n = std::size_t{image.width} * image.height; i < n; ++i) {
    for (std::size_t c = 0; c < 3; ++c) out.rgb[i * 3 + c] = srgb_encode_8bit(image.rgba[i * 4 + c]);
  }
  return out;
}

std::string encode_png(const Rgb8Image& image) { return encode("png", png_spec(image), image.rgb.data()); }

std::string encode_image(ImageFormat format, const FloatImage& image) {
  if (const std::size_t bad = image.non_finite_count(); bad > 0) {
    throw std::runtime_error(fmt::format("refusing to write the image: {} non-finite values in the render", bad));
  }
  if (format == ImageFormat::png) return encode_png(to_srgb8(image));
  std::vector<float> rgb(std::size_t{image.width} * image.height * 3);
  for (std::size_t i = 0; i < rgb.size() / 3; ++i) {
    for (std::size_t c = 0; c < 3; ++c) rgb[i * 3 + c] = image.rgba[i * 4 + c];
  }
  OIIO::ImageSpec spec(static_cast<int>(image.width), static_cast<int>(image.height), 3, OIIO::TypeDesc::FLOAT);
  spec.attribute("oiio:ColorSpace", "Linear");
  spec.attribute("compression", "zip");
  // OpenImageIO stamps EXR files with the current time unless DateTime is set; empty suppresses it, so the same
  // render gives the same bytes (tested).
  spec.attribute("DateTime", "");
  return encode("openexr", spec, rgb.data());
}

void write_png_to(const std::filesystem::path& file, const Rgb8Image& image) { write_checked(file, encode_png(image)); }

void write_image_to(const std::filesystem::path& file, ImageFormat format, const FloatImage& image) {
  write_checked(file, encode_image(format, image));
}

}  // namespace fcomb::render
