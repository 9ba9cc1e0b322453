// The GLSL templates of shaders/export/ (file name -> text), embedded at build time by cmake/EmbedText.cmake.
#pragma once

#include <string_view>

namespace fcomb::brdf {

// Throws std::out_of_range for a name that is not embedded.
std::string_view export_glsl(std::string_view name);

}  // namespace fcomb::brdf
