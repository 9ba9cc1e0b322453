#include "scene/normal_generation.hpp"

namespace fcomb::render {

std::vector<glm::vec3> smooth_normals(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices) {
  std::vector<glm::dvec3> sum(positions.size(), glm::dvec3(0.0));
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const glm::dvec3 p0(positions[indices[t]]);
    const glm::dvec3 p1(positions[indices[t + 1]]);
    const glm::dvec3 p2(positions[indices[t + 2]]);
    const glm::dvec3 face = glm::cross(p1 - p0, p2 - p0);
    for (std::size_t k = 0; k < 3; ++k) sum[indices[t + k]] += face;
  }
  std::vector<glm::vec3> out(positions.size());
  for (std::size_t i = 0; i < sum.size(); ++i) {
    const double len = glm::length(sum[i]);
    out[i] = len > 0.0 ? glm::vec3(sum[i] / len) : glm::vec3(0.0f, 1.0f, 0.0f);
  }
  return out;
}

}  // namespace fcomb::render
