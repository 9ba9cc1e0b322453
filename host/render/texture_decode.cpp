#include "render/texture_decode.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>
#include <tiny_gltf.h>

#include "render/input_error.hpp"

namespace fcomb::render {
namespace {

// The container by its magic bytes, not the URI or mimeType (files are often misnamed).
const char* sniff(const unsigned char* b, std::size_t size) {
  static const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (size >= 8 && std::memcmp(b, png, 8) == 0) return "image.png";
  if (size >= 3 && b[0] == 0xff && b[1] == 0xd8 && b[2] == 0xff) return "image.jpg";
  return nullptr;
}

// libpng reports some errors by printing "libpng error: ..." to stderr itself before OpenImageIO sees them, which
// breaks the one-line error contract; the decoder's reason reaches the InputError through OpenImageIO anyway. So
// stderr points at /dev/null while a decoder runs (single-threaded: nothing else writes meanwhile).
class QuietStderr {
 public:
  QuietStderr() {
    std::fflush(stderr);
    saved_ = ::dup(STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (saved_ >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
    if (null >= 0) ::close(null);
  }
  ~QuietStderr() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    ::dup2(saved_, STDERR_FILENO);
    ::close(saved_);
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  int saved_ = -1;
};

std::string flat(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s.empty() ? "decoder failed" : s;
}

std::string image_name(const tinygltf::Image& image, int index) {
  std::string n = fmt::format("image {}", index);
  if (!image.uri.empty() && image.uri.rfind("data:", 0) != 0) return n + " '" + image.uri + "'";
  if (!image.name.empty()) return n + " '" + image.name + "'";
  return n;
}

}  // namespace

TextureImage decode_image_bytes(const unsigned char* bytes, std::size_t size, const std::string& name,
                                uint64_t& budget) {
  const char* kind = sniff(bytes, size);
  if (!kind) throw InputError(name + ": not a PNG or JPEG (the formats glTF 2.0 allows)");
  const QuietStderr quiet;
  OIIO::Filesystem::IOMemReader proxy(bytes, size);
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // glTF colours are not premultiplied
  auto in = OIIO::ImageInput::create(kind, false, &config, &proxy);
  if (!in) throw InputError(fmt::format("{}: cannot decode: {}", name, flat(OIIO::geterror())));
  OIIO::ImageSpec spec;
  if (!in->set_ioproxy(&proxy) || !in->open(kind, spec, config)) {
    throw InputError(fmt::format("{}: cannot decode: {}", name, flat(in->geterror())));
  }
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || spec.nchannels > 4) {
    throw InputError(
        fmt::format("{}: unsupported layout ({}x{}, {} channels)", name, spec.width, spec.height, spec.nchannels));
  }
  const auto w = static_cast<uint32_t>(spec.width);
  const auto h = static_cast<uint32_t>(spec.height);
  if (w > kMaxTextureSide || h > kMaxTextureSide) {
    throw InputError(fmt::format("{}: {}x{} exceeds the limit of {} pixels per side", name, w, h, kMaxTextureSide));
  }
  const uint64_t pixels = uint64_t{w} * h;
  if (pixels > budget) {
    throw InputError(fmt::format("{}: {}x{} exceeds the scene's remaining texture budget ({} of {} pixels left)", name,
                                 w, h, budget, kMaxTexturePixels));
  }
  budget -= pixels;
  const auto channels = static_cast<uint32_t>(spec.nchannels);
  std::vector<uint8_t> raw(pixels * channels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, raw.data())) {
    throw InputError(fmt::format("{}: cannot decode: {}", name, flat(in->geterror())));
  }
  TextureImage out;
  out.name = name;
  out.width = w;
  out.height = h;
  out.rgba.resize(pixels * 4);
  for (uint64_t i = 0; i < pixels; ++i) {
    const uint8_t* s = &raw[i * channels];
    uint8_t* d = &out.rgba[i * 4];
    const bool grey = channels <= 2;
    d[0] = s[0];
    d[1] = grey ? s[0] : s[1];
    d[2] = grey ? s[0] : s[2];
    d[3] = channels == 2 ? s[1] : (channels == 4 ? s[3] : 255);
  }
  return out;
}

bool decode_gltf_image(tinygltf::Image* image, int index, std::string* err, std::string*, int, int,
                       const unsigned char* bytes, int size, void* user) {
  auto& ctx = *static_cast<ImageDecodeContext*>(user);
  const std::string name = image_name(*image, index);
  try {
    // tinygltf passes a bufferView image's bytes without checking the view against its buffer: check first.
    if (image->bufferView >= 0 && ctx.model) {
      const auto& views = ctx.model->bufferViews;
      const auto v = static_cast<std::size_t>(image->bufferView);
      if (v >= views.size() || views[v].buffer < 0 ||
          static_cast<std::size_t>(views[v].buffer) >= ctx.model->buffers.size()) {
        throw InputError(name + ": bufferView or its buffer does not exist");
      }
      const std::size_t buffer_size = ctx.model->buffers[static_cast<std::size_t>(views[v].buffer)].data.size();
      if (views[v].byteOffset > buffer_size || views[v].byteLength > buffer_size - views[v].byteOffset) {
        throw InputError(fmt::format("{}: bufferView {} runs past its buffer of {} bytes", name, v, buffer_size));
      }
    }
    if (size <= 0) throw InputError(name + ": no bytes");
    TextureImage decoded = decode_image_bytes(bytes, static_cast<std::size_t>(size), name, ctx.budget);
    image->width = static_cast<int>(decoded.width);
    image->height = static_cast<int>(decoded.height);
    image->component = 4;
    image->bits = 8;
    image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image->image = std::move(decoded.rgba);
    return true;
  } catch (const InputError& e) {
    if (err) *err += e.what();
    return false;
  }
}

}  // namespace fcomb::render
