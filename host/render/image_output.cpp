#include "render/image_output.hpp"

#include <algorithm>
#include <cctype>
#include <string>

#include <unistd.h>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

namespace fcomb::render {
namespace {

std::filesystem::path temp_path(const std::filesystem::path& path) {
    return std::filesystem::path(path).concat(fmt::format(".tmp{}", ::getpid()));
}

// Writes `pixels` (type, channels) via a temporary file and renames it over `path`.
void write_atomically(const std::filesystem::path& path, const char* format, const OIIO::ImageSpec& spec,
                      const void* pixels) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!path.parent_path().empty()) {
        fs::create_directories(path.parent_path(), ec);
        if (ec) throw ImageWriteError(fmt::format("cannot create folder {}: {}", path.parent_path().string(), ec.message()));
    }
    const fs::path tmp = temp_path(path);
    // By format name, not file name: the temporary file's extension would not tell OpenImageIO the format.
    auto out = OIIO::ImageOutput::create(format);
    if (!out) throw ImageWriteError(fmt::format("OpenImageIO has no {} writer: {}", format, OIIO::geterror()));
    bool ok = out->open(tmp.string(), spec) && out->write_image(spec.format, pixels) && out->close();
    if (!ok) {
        const std::string why = out->geterror();
        out.reset();
        fs::remove(tmp, ec);
        throw ImageWriteError(fmt::format("cannot write {}: {}", path.string(), why.empty() ? "write failed" : why));
    }
    out.reset();
    fs::rename(tmp, path, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        throw ImageWriteError(fmt::format("cannot move {} into place: {}", path.string(), ec.message()));
    }
}

}  // namespace

ImageFormat image_format_for(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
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

void write_png(const std::filesystem::path& path, const Rgb8Image& image) {
    OIIO::ImageSpec spec(static_cast<int>(image.width), static_cast<int>(image.height), 3, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", "sRGB");
    write_atomically(path, "png", spec, image.rgb.data());
}

void write_image(const std::filesystem::path& path, const FloatImage& image) {
    const ImageFormat format = image_format_for(path);
    if (const std::size_t bad = image.non_finite_count(); bad > 0) {
        throw std::runtime_error(fmt::format("refusing to write {}: {} non-finite values in the render", path.string(), bad));
    }
    if (format == ImageFormat::png) {
        write_png(path, to_srgb8(image));
        return;
    }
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
    write_atomically(path, "openexr", spec, rgb.data());
}

}  // namespace fcomb::render
