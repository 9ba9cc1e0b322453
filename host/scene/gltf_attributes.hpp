// The optional vertex attributes a material can use (TEXCOORD_0, TEXCOORD_1, COLOR_0, TANGENT), read into a
// MeshPrimitive whose positions are already read. Kept apart from the POSITION / NORMAL / index reading.
#pragma once

#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace tinygltf {
class Model;
struct Primitive;
}  // namespace tinygltf

namespace fcomb::render {

// Throws InputError for a wrong type, a count other than POSITION's, or non-finite values. A TANGENT with a zero
// xyz or a w other than +-1 is dropped with a warning (the shader then builds its frame from derivatives).
void read_optional_attributes(const tinygltf::Model& model, const tinygltf::Primitive& primitive, MeshPrimitive& out,
                              std::vector<std::string>& warnings);

}  // namespace fcomb::render
