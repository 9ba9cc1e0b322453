// glTF primitive modes (glTF 2.0 spec §3.7.2.1, mesh.primitive.mode) turned into the one topology the renderer
// draws, a triangle list. Strips and fans keep the spec's winding; points and lines have no surface to shade
// with a lobe and are left out by the loader (with a warning and a note in the render JSON).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fcomb::render {

inline constexpr int kModePoints = 0;
inline constexpr int kModeLines = 1;
inline constexpr int kModeLineLoop = 2;
inline constexpr int kModeLineStrip = 3;
inline constexpr int kModeTriangles = 4;  // also what an absent mode means
inline constexpr int kModeTriangleStrip = 5;
inline constexpr int kModeTriangleFan = 6;

// "TRIANGLE_STRIP" etc.; "mode N" for a value outside 0..6.
std::string mode_name(int mode);
// TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN (and -1, tinygltf's "absent").
bool mode_has_triangles(int mode);

// The triangle list of `vertices` (the primitive's indices, or 0..n-1 without indices) drawn in `mode`, three
// indices per triangle. Strip triangle i is (v_i, v_{i+1+i%2}, v_{i+2-i%2}), fan triangle i is (v_{i+1}, v_{i+2},
// v_0), as the spec defines them. Throws InputError naming `what` when the count does not fit the mode
// (TRIANGLES: a positive multiple of 3; strip and fan: at least 3) or the mode draws no triangles.
std::vector<uint32_t> triangle_list(int mode, const std::vector<uint32_t>& vertices, const std::string& what);

}  // namespace fcomb::render
