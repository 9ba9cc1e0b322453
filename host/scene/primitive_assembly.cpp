#include "scene/primitive_assembly.hpp"

#include <fmt/format.h>

#include "scene/input_error.hpp"

namespace fcomb::render {

std::string mode_name(int mode) {
  switch (mode) {
    case kModePoints: return "POINTS";
    case kModeLines: return "LINES";
    case kModeLineLoop: return "LINE_LOOP";
    case kModeLineStrip: return "LINE_STRIP";
    case -1:
    case kModeTriangles: return "TRIANGLES";
    case kModeTriangleStrip: return "TRIANGLE_STRIP";
    case kModeTriangleFan: return "TRIANGLE_FAN";
    default: return fmt::format("mode {}", mode);
  }
}

bool mode_has_triangles(int mode) {
  return mode == -1 || mode == kModeTriangles || mode == kModeTriangleStrip || mode == kModeTriangleFan;
}

std::vector<uint32_t> triangle_list(int mode, const std::vector<uint32_t>& vertices, const std::string& what) {
  const std::size_t n = vertices.size();
  if (mode == -1 || mode == kModeTriangles) {
    if (n == 0 || n % 3 != 0) {
      throw InputError(fmt::format("{}: {} indices is not a positive multiple of 3 (TRIANGLES)", what, n));
    }
    return vertices;
  }
  if (mode != kModeTriangleStrip && mode != kModeTriangleFan) {
    throw InputError(fmt::format("{}: {} has no triangles", what, mode_name(mode)));
  }
  if (n < 3) throw InputError(fmt::format("{}: {} of {} vertices has no triangle (needs 3)", what, mode_name(mode), n));
  std::vector<uint32_t> out;
  out.reserve(3 * (n - 2));
  for (std::size_t i = 0; i + 2 < n; ++i) {
    if (mode == kModeTriangleStrip) {
      // Every other strip triangle swaps its last two vertices so that all keep the first one's winding.
      const std::size_t odd = i % 2;
      out.insert(out.end(), {vertices[i], vertices[i + 1 + odd], vertices[i + 2 - odd]});
    } else {
      out.insert(out.end(), {vertices[i + 1], vertices[i + 2], vertices[0]});
    }
  }
  return out;
}

}  // namespace fcomb::render
