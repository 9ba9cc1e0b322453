// Smooth vertex normals for primitives that come without them.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace fcomb::render {

// Area-weighted: each vertex gets the normalised sum of the unnormalised face normals (p1 - p0) x (p2 - p0) of the
// triangles using it (|cross| = twice the area, so big faces count more and slivers barely at all), in the
// counter-clockwise (glTF front-face) orientation. Vertices shared by no non-degenerate triangle get +Y.
// Accumulates in double so huge, many-triangle meshes do not lose small faces.
std::vector<glm::vec3> smooth_normals(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices);

}  // namespace fcomb::render
