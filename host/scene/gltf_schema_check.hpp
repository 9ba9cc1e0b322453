// The glTF 2.0 JSON schema's rules (minimum, maximum, exclusions, required members, types, enumerations) for
// every property fcomb reads, checked on the raw JSON. tinygltf cannot be relied on for them: it parses
// byteOffset into size_t, takes an explicit -1 index or a light range of 0 for "absent", drops an optional
// factor of the wrong shape and keeps the default, and accepts any asset.version or extensionsRequired.
#pragma once

#include <nlohmann/json_fwd.hpp>

namespace fcomb::render {

// The extensions fcomb implements; extensionsRequired naming any other makes the file unloadable, and any other in
// extensionsUsed is ignored with one warning naming it (Scene::ignored_extensions).
inline constexpr const char* kImplementedExtensions[] = {"KHR_lights_punctual", "KHR_texture_transform",
                                                         "KHR_materials_unlit", "KHR_materials_emissive_strength"};

// Throws InputError (one line, "<json path> <problem> (<schema file>)") at the first rule `doc` breaks. `doc` is
// the whole document, already bounded in size and depth (gltf_json_bounds.hpp).
void check_gltf_schema(const nlohmann::json& doc);

}  // namespace fcomb::render
