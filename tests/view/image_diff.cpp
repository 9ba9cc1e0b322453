// fcomb_view_image_diff A B [--exclude-top ROWS] [--max-diff CODES] [--expect-different]
// Compares two 8-bit RGB images, each a PNG (read with OpenImageIO) or an X window dump (xwd -id, parsed here: the
// XWD format is one header of big-endian 32-bit fields, the window name, the colour map, then ZPixmap rows), and
// prints the max and mean absolute difference in 8-bit codes over every channel outside the top ROWS rows (the
// viewer's overlay band). Exit 0 when max <= CODES (or, with --expect-different, when max > CODES), 1 otherwise,
// 2 when a file cannot be read or the sizes differ.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>

namespace {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;
};

uint32_t be32(const std::vector<uint8_t>& b, std::size_t at) {
  return (uint32_t{b[at]} << 24) | (uint32_t{b[at + 1]} << 16) | (uint32_t{b[at + 2]} << 8) | uint32_t{b[at + 3]};
}

int shift_of(uint32_t mask) {
  int s = 0;
  while (mask != 0 && (mask & 1u) == 0) {
    mask >>= 1;
    ++s;
  }
  return s;
}

std::optional<Image> read_xwd(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<uint8_t> b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (b.size() < 100) return std::nullopt;
  enum {
    header_size,
    file_version,
    pixmap_format,
    pixmap_depth,
    pixmap_width,
    pixmap_height,
    xoffset,
    byte_order,
    bitmap_unit,
    bitmap_bit_order,
    bitmap_pad,
    bits_per_pixel,
    bytes_per_line,
    visual_class,
    red_mask,
    green_mask,
    blue_mask,
    bits_per_rgb,
    colormap_entries,
    ncolors
  };
  const auto field = [&](int i) { return be32(b, static_cast<std::size_t>(i) * 4); };
  if (field(file_version) != 7 || field(pixmap_format) != 2 || field(bits_per_pixel) != 32) {
    std::fprintf(stderr, "%s: not a 32-bit ZPixmap XWD (version %u, format %u, %u bpp)\n", path.c_str(),
                 field(file_version), field(pixmap_format), field(bits_per_pixel));
    return std::nullopt;
  }
  Image img;
  img.width = static_cast<int>(field(pixmap_width));
  img.height = static_cast<int>(field(pixmap_height));
  const std::size_t pitch = field(bytes_per_line);
  const std::size_t data = std::size_t{field(header_size)} + std::size_t{field(ncolors)} * 12;
  if (b.size() < data + pitch * static_cast<std::size_t>(img.height)) return std::nullopt;
  const uint32_t masks[3] = {field(red_mask), field(green_mask), field(blue_mask)};
  const bool msb_first = field(byte_order) == 1;
  img.rgb.resize(static_cast<std::size_t>(img.width) * img.height * 3);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const std::size_t at = data + static_cast<std::size_t>(y) * pitch + static_cast<std::size_t>(x) * 4;
      const uint32_t px = msb_first ? be32(b, at)
                                    : (uint32_t{b[at]} | (uint32_t{b[at + 1]} << 8) | (uint32_t{b[at + 2]} << 16) |
                                       (uint32_t{b[at + 3]} << 24));
      for (int c = 0; c < 3; ++c) {
        img.rgb[(static_cast<std::size_t>(y) * img.width + x) * 3 + c] =
            static_cast<uint8_t>((px & masks[c]) >> shift_of(masks[c]));
      }
    }
  }
  return img;
}

std::optional<Image> read_png(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return std::nullopt;
  const OIIO::ImageSpec& spec = in->spec();
  Image img;
  img.width = spec.width;
  img.height = spec.height;
  std::vector<uint8_t> all(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  if (spec.nchannels < 3 || !in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, all.data())) {
    return std::nullopt;
  }
  img.rgb.resize(static_cast<std::size_t>(img.width) * img.height * 3);
  for (std::size_t p = 0; p < img.rgb.size() / 3; ++p) {
    for (int c = 0; c < 3; ++c) img.rgb[p * 3 + c] = all[p * spec.nchannels + c];
  }
  return img;
}

std::optional<Image> read_any(const std::string& path) {
  const bool xwd = path.size() > 4 && path.compare(path.size() - 4, 4, ".xwd") == 0;
  return xwd ? read_xwd(path) : read_png(path);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s A B [--exclude-top ROWS] [--max-diff CODES] [--expect-different]\n", argv[0]);
    return 2;
  }
  int exclude_top = 0;
  int max_allowed = 0;
  bool expect_different = false;
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--exclude-top" && i + 1 < argc) {
      exclude_top = std::atoi(argv[++i]);
    } else if (a == "--max-diff" && i + 1 < argc) {
      max_allowed = std::atoi(argv[++i]);
    } else if (a == "--expect-different") {
      expect_different = true;
    } else {
      std::fprintf(stderr, "unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  const auto a = read_any(argv[1]);
  const auto b = read_any(argv[2]);
  if (!a || !b) {
    std::fprintf(stderr, "cannot read %s\n", !a ? argv[1] : argv[2]);
    return 2;
  }
  if (a->width != b->width || a->height != b->height) {
    std::fprintf(stderr, "sizes differ: %dx%d vs %dx%d\n", a->width, a->height, b->width, b->height);
    return 2;
  }
  int max_diff = 0;
  double sum = 0.0;
  std::size_t count = 0;
  std::size_t differing = 0;
  for (int y = exclude_top; y < a->height; ++y) {
    for (int x = 0; x < a->width; ++x) {
      bool differs = false;
      for (int c = 0; c < 3; ++c) {
        const std::size_t i = (static_cast<std::size_t>(y) * a->width + x) * 3 + c;
        const int d = std::abs(int{a->rgb[i]} - int{b->rgb[i]});
        max_diff = std::max(max_diff, d);
        sum += d;
        ++count;
        differs = differs || d > 0;
      }
      differing += differs ? 1 : 0;
    }
  }
  const double mean = count > 0 ? sum / static_cast<double>(count) : 0.0;
  std::printf("%s vs %s: %dx%d, rows %d.., max |diff| %d, mean |diff| %.6f (8-bit codes), %zu pixels differ\n", argv[1],
              argv[2], a->width, a->height, exclude_top, max_diff, mean, differing);
  const bool within = max_diff <= max_allowed;
  return (expect_different ? !within : within) ? 0 : 1;
}
