// Reading glTF accessors without trusting the file: every index, offset, stride and count is checked against the
// buffers before a byte is read, and the values themselves (finite positions, indices below the vertex count).
// Everything throws InputError with a message naming the accessor and what is wrong.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace tinygltf {
class Model;
}

namespace fcomb::render {

// A FLOAT VEC3 accessor (POSITION, NORMAL), sparse applied (scene/gltf_accessor.hpp).
std::vector<glm::vec3> read_vec3_accessor(const tinygltf::Model& model, int accessor, const std::string& what);
// A SCALAR UNSIGNED_BYTE / UNSIGNED_SHORT / UNSIGNED_INT accessor, sparse applied, widened to 32 bits.
std::vector<uint32_t> read_index_accessor(const tinygltf::Model& model, int accessor, const std::string& what);

// Throws unless every value is finite.
void require_finite(const std::vector<glm::vec3>& values, const std::string& what);
// Throws unless every index < vertex_count (the count per mode is scene/primitive_assembly.hpp's).
void require_indices_below(const std::vector<uint32_t>& indices, std::size_t vertex_count, const std::string& what);
// True when every normal is finite with length in [0.5, 2] (unit within sloppy exporter precision); callers
// regenerate the normals otherwise. Accepted normals are renormalised.
bool normalize_normals(std::vector<glm::vec3>& normals);

}  // namespace fcomb::render
