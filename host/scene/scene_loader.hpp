// glTF 2.0 (.gltf with external or embedded buffers, or binary .glb) to a validated render::Scene.
#pragma once

#include <filesystem>

#include "scene/scene.hpp"

namespace fcomb::render {

// Loads the default scene (else scene 0, else every root node) with its node hierarchy, triangle primitives
// (strips and fans as triangle lists; points and lines skipped, listed in Scene::skipped_primitives; sparse accessors
// applied),
// materials (baseColorFactor, roughnessFactor, extras.fcomb.{shininess,model}), KHR_lights_punctual lights and the
// first perspective camera. Binary or text is decided by the file's magic bytes, not its extension. Materials'
// textures, samplers and optional vertex attributes are read too (gltf_materials.hpp, gltf_attributes.hpp); images
// are decoded with size limits (texture_decode.hpp). Throws InputError, one line, for a missing or unreadable file,
// JSON over 64 MiB or nested deeper than 64 (checked before any parse), a break of the glTF 2.0 schema's rules for
// a property fcomb reads, an unsupported asset.version or extensionsRequired, tinygltf's parse errors, bad sparse data,
// index counts that do not fit the mode, a missing POSITION, accessors out of range, indices past the vertex count,
// non-finite positions or transforms, node cycles, or a scene with nothing to draw.
Scene load_scene(const std::filesystem::path& path);

}  // namespace fcomb::render
