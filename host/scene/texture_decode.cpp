#include "scene/texture_decode.hpp"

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

#include "scene/input_error.hpp"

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

// 1 to 4 channels to RGBA: grey replicated, alpha `opaque` when absent.
template <typename T>
std::vector<T> to_rgba(const std::vector<T>& raw, uint32_t channels, T opaque) {
  const std::size_t pixels = raw.size() / channels;
  std::vector<T> out(pixels * 4);
  for (std::size_t i = 0; i < pixels; ++i) {
    const T* s = &raw[i * channels];
    T* d = &out[i * 4];
    const bool grey = channels <= 2;
    d[0] = s[0];
    d[1] = grey ? s[0] : s[1];
    d[2] = grey ? s[0] : s[2];
    d[3] = channels == 2 ? s[1] : (channels == 4 ? s[3] : opaque);
  }
  return out;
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
  const bool wide = spec.format.basetype == OIIO::TypeDesc::UINT16;
  const uint64_t cost = pixels * (wide ? 3 : 1);  // a 16-bit image is kept twice: RGBA16 and its RGBA8 rounding
  if (cost > budget) {
    throw InputError(fmt::format("{}: {}x{}{} exceeds the scene's remaining texture budget ({} of {} pixels left)",
                                 name, w, h, wide ? " (16-bit, counted 3 times)" : "", budget, kMaxTexturePixels));
  }
  budget -= cost;
  const auto channels = static_cast<uint32_t>(spec.nchannels);
  TextureImage out;
  out.name = name;
  out.width = w;
  out.height = h;
  // A 16-bit PNG keeps its 16 bits (a roughness texture's precision is n's); JPEG and 8-bit PNGs are 8-bit.
  if (wide) {
    std::vector<uint16_t> raw(pixels * channels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT16, raw.data())) {
      throw InputError(fmt::format("{}: cannot decode: {}", name, flat(in->geterror())));
    }
    out.rgba16 = to_rgba(raw, channels, uint16_t{65535});
    out.rgba = to_8_bits(out.rgba16);
    return out;
  }
  std::vector<uint8_t> raw(pixels * channels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, raw.data())) {
    throw InputError(fmt::format("{}: cannot decode: {}", name, flat(in->geterror())));
  }
  out.rgba = to_rgba(raw, channels, uint8_t{255});
  return out;
}

std::vector<uint8_t> to_8_bits(const std::vector<uint16_t>& v) {
  std::vector<uint8_t> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = static_cast<uint8_t>((uint32_t{v[i]} * 255u + 32767u) / 65535u);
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
    if (decoded.rgba16.empty()) {
      image->bits = 8;
      image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
      image->image = std::move(decoded.rgba);
    } else {
      image->bits = 16;
      image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
      image->image.resize(decoded.rgba16.size() * 2);
      std::memcpy(image->image.data(), decoded.rgba16.data(), image->image.size());  // little-endian hosts
    }
    return true;
  } catch (const InputError& e) {
    if (err) *err += e.what();
    return false;
  }
}

}  // namespace fcomb::render
