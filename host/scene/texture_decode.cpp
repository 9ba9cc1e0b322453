#include "scene/texture_decode.hpp"

#include <fcntl.h>
#include <png.h>
#include <unistd.h>

#include <algorithm>
#include <csetjmp>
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

uint32_t be32(const unsigned char* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | uint32_t{p[3]};
}
uint32_t be16(const unsigned char* p) { return (uint32_t{p[0]} << 8) | uint32_t{p[1]}; }

void check_side(uint32_t w, uint32_t h, const std::string& name) {
  if (w > kMaxTextureSide || h > kMaxTextureSide) {
    throw InputError(fmt::format("{}: {}x{} exceeds the limit of {} pixels per side", name, w, h, kMaxTextureSide));
  }
}

// A palette image's indices must name palette entries (PNG 11.2.3, PLTE: "the number of palette entries shall not
// exceed the range that can be represented in the image bit depth"; an index past the last entry is an error).
// libpng only warns about it on read, and OpenImageIO drops the warning, so the indices are read here with libpng,
// one row at a time, unexpanded. Only for a palette shorter than 2^depth, where an index can be out of range.
struct PngSource {
  const unsigned char* data;
  std::size_t size;
  std::size_t at;
};

[[noreturn]] void png_fail(png_structp png, png_const_charp) { std::longjmp(png_jmpbuf(png), 1); }
void png_quiet(png_structp, png_const_charp) {}
void png_source(png_structp png, png_bytep out, png_size_t n) {
  auto* src = static_cast<PngSource*>(png_get_io_ptr(png));
  if (n > src->size - src->at) png_error(png, "truncated");
  std::memcpy(out, src->data + src->at, n);
  src->at += n;
}

// The largest index in the image, or -1 when libpng cannot read it (the decoder then says why). Two setjmp points:
// the row buffer is sized between them, so nothing a longjmp could leave indeterminate is used after one.
int max_palette_index(const unsigned char* b, std::size_t size) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, png_fail, png_quiet);
  if (!png) return -1;
  png_infop info = png_create_info_struct(png);
  PngSource src{b, size, 0};
  volatile bool header = false;
  volatile int max = -1;
  int passes = 0;
  png_uint_32 h = 0;
  std::size_t row_bytes = 0;
  if (info && setjmp(png_jmpbuf(png)) == 0) {
    png_set_read_fn(png, &src, png_source);
    png_read_info(png, info);
    png_set_packing(png);  // 1, 2, 4-bit indices to one byte each, no palette expansion
    passes = png_set_interlace_handling(png);
    png_read_update_info(png, info);
    row_bytes = png_get_rowbytes(png, info);
    h = png_get_image_height(png, info);
    header = true;
  }
  if (header) {
    std::vector<png_byte> row(row_bytes);
    if (setjmp(png_jmpbuf(png)) == 0) {
      int m = 0;
      for (int pass = 0; pass < passes; ++pass) {
        for (png_uint_32 y = 0; y < h; ++y) {
          png_read_row(png, row.data(), nullptr);
          for (png_byte v : row) m = std::max<int>(m, v);
        }
      }
      max = m;
    }
  }
  png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
  return max;
}

// PNG (ISO/IEC 15948, section 5): the chunks from IHDR to IEND must cover the bytes exactly (nothing after IEND),
// and the IDAT data must be able to hold the pixels IHDR claims: deflate expands at most 1032:1 (RFC 1951's longest
// match, 258 bytes, in a code of at least 2 bits), so fewer compressed bytes than raw / 1032 is a lie.
void check_png(const unsigned char* b, std::size_t size, const std::string& name) {
  std::size_t pos = 8;
  uint64_t idat = 0;
  uint32_t w = 0, h = 0, depth = 0, colour = 0, palette = 0;
  bool first = true;
  while (true) {
    if (size - pos < 12) throw InputError(name + ": truncated PNG (no IEND chunk)");
    const uint32_t length = be32(b + pos);
    const unsigned char* type = b + pos + 4;
    if (length > size - pos - 12) throw InputError(name + ": truncated PNG (a chunk runs past the end)");
    if (first) {
      if (std::memcmp(type, "IHDR", 4) != 0 || length != 13) throw InputError(name + ": PNG without IHDR first");
      w = be32(b + pos + 8);
      h = be32(b + pos + 12);
      depth = b[pos + 16];
      colour = b[pos + 17];
      first = false;
    }
    if (std::memcmp(type, "IDAT", 4) == 0) idat += length;
    if (std::memcmp(type, "PLTE", 4) == 0) palette = length / 3;
    pos += 12 + std::size_t{length};
    if (std::memcmp(type, "IEND", 4) == 0) break;
  }
  if (pos != size) {
    throw InputError(fmt::format("{}: {} bytes after the PNG's IEND chunk (trailing data)", name, size - pos));
  }
  check_side(w, h, name);
  const uint32_t channels = colour == 0 || colour == 3 ? 1 : colour == 2 ? 3 : colour == 4 ? 2 : 4;
  const uint64_t row = 1 + (uint64_t{w} * channels * std::max(depth, 1u) + 7) / 8;
  const uint64_t raw = row * h;
  if (idat * 1032 + 1032 * 16 < raw) {  // 16: the zlib header, checksum and block headers, generously
    throw InputError(
        fmt::format("{}: PNG header claims {}x{}, but {} bytes of IDAT cannot hold {} bytes (deflate "
                    "expands at most 1032:1)",
                    name, w, h, idat, raw));
  }
  if (colour == 3 && depth <= 8 && palette < (1u << depth)) {
    const int max = max_palette_index(b, size);
    if (max >= static_cast<int>(palette)) {
      throw InputError(fmt::format("{}: PNG palette index {} past its {} palette entries", name, max, palette));
    }
  }
}

// JPEG (ITU-T T.81, Annex B): markers from SOI to EOI covering the bytes exactly (a file cut inside its scan data has
// no EOI), Huffman coding (arithmetic coding is refused), and enough scan data for the size SOF claims: every MCU
// costs at least one bit in the first scan, so a header claiming 16384x8192 over a kilobyte is refused before
// anything is allocated.
void check_jpeg(const unsigned char* b, std::size_t size, const std::string& name) {
  std::size_t pos = 2;
  uint64_t scan_bytes = 0;
  uint32_t w = 0, h = 0, hmax = 1, vmax = 1;
  bool sof = false;
  while (true) {
    while (pos < size && b[pos] == 0xff && pos + 1 < size && b[pos + 1] == 0xff) ++pos;  // fill bytes
    if (size - pos < 2) throw InputError(name + ": truncated JPEG (no end-of-image marker)");
    if (b[pos] != 0xff) throw InputError(fmt::format("{}: corrupt JPEG (no marker at byte {})", name, pos));
    const unsigned char m = b[pos + 1];
    pos += 2;
    if (m == 0xd9) break;                                 // EOI
    if ((m >= 0xd0 && m <= 0xd7) || m == 0x01) continue;  // RSTn, TEM: no length
    if (size - pos < 2) throw InputError(name + ": truncated JPEG (in a marker segment)");
    const uint32_t length = be16(b + pos);
    if (length < 2 || length > size - pos) throw InputError(name + ": truncated JPEG (a segment runs past the end)");
    const bool is_sof = m >= 0xc0 && m <= 0xcf && m != 0xc4 && m != 0xc8 && m != 0xcc;
    if (is_sof) {
      if (m >= 0xc9) throw InputError(name + ": arithmetic-coded JPEG is not supported");
      if (length < 8) throw InputError(name + ": corrupt JPEG (short SOF segment)");
      h = be16(b + pos + 3);
      w = be16(b + pos + 5);
      const uint32_t n = b[pos + 7];
      if (length < 8 + 3 * n) throw InputError(name + ": corrupt JPEG (short SOF segment)");
      for (uint32_t c = 0; c < n; ++c) {
        const unsigned char f = b[pos + 8 + 3 * c + 1];
        hmax = std::max<uint32_t>(hmax, std::max(f >> 4, 1));
        vmax = std::max<uint32_t>(vmax, std::max(f & 15, 1));
      }
      sof = true;
    }
    pos += length;
    if (m == 0xda) {  // SOS: entropy-coded data follows, up to the next marker other than RSTn or a stuffed 0xff00
      if (!sof) throw InputError(name + ": corrupt JPEG (scan before its frame header)");
      const std::size_t start = pos;
      while (pos + 1 < size && !(b[pos] == 0xff && b[pos + 1] != 0x00 && (b[pos + 1] < 0xd0 || b[pos + 1] > 0xd7))) {
        ++pos;
      }
      if (pos + 1 >= size) throw InputError(name + ": truncated JPEG (cut inside its scan data)");
      scan_bytes += pos - start;
    }
  }
  if (pos != size) {
    throw InputError(
        fmt::format("{}: {} bytes after the JPEG's end-of-image marker (trailing data)", name, size - pos));
  }
  if (!sof) throw InputError(name + ": corrupt JPEG (no frame header)");
  check_side(w, h, name);
  const uint64_t mcus = uint64_t{(w + 8 * hmax - 1) / (8 * hmax)} * ((h + 8 * vmax - 1) / (8 * vmax));
  if (scan_bytes * 8 < mcus) {
    throw InputError(fmt::format("{}: JPEG header claims {}x{}, but {} bytes of scan data cannot hold its {} blocks",
                                 name, w, h, scan_bytes, mcus));
  }
}

}  // namespace

void check_image_structure(const unsigned char* bytes, std::size_t size, const std::string& name) {
  const char* kind = sniff(bytes, size);
  if (!kind) throw InputError(name + ": not a PNG or JPEG (the formats glTF 2.0 allows)");
  if (kind[6] == 'p') {
    check_png(bytes, size, name);
  } else {
    check_jpeg(bytes, size, name);
  }
}

TextureImage decode_image_bytes(const unsigned char* bytes, std::size_t size, const std::string& name,
                                uint64_t& budget) {
  const char* kind = sniff(bytes, size);
  if (!kind) throw InputError(name + ": not a PNG or JPEG (the formats glTF 2.0 allows)");
  check_image_structure(bytes, size, name);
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
