# The GLSL pack: library includes in include/fcomb/ (installed for engines), fcomb's own kernels in conform/ and
# the renderer's shaders in render/.
set(FCOMB_GLSL_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include CACHE INTERNAL "fcomb GLSL include directory")

fcomb_add_spirv(fcomb_kernels_spirv FCOMB_KERNEL_SPV
  conform/evaluate.comp
  conform/evaluate_f16.comp
  conform/evaluate_pieces.comp
  conform/evaluate_brdf.comp
  INCLUDE_DIRS include
  OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/spirv
)

# fcomb render / compare: one vertex shader, one fragment shader specialised per model (FCOMB_MODEL, constant_id 0).
fcomb_add_spirv(fcomb_render_spirv FCOMB_RENDER_SPV
  render/mesh.vert
  render/shade.frag
  render/mesh_textured.vert
  render/shade_textured.frag
  INCLUDE_DIRS include
  OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/spirv
)
# Everything fcomb runs is embedded in the executable.
set(FCOMB_EMBEDDED_SPV ${FCOMB_KERNEL_SPV} ${FCOMB_RENDER_SPV})

set(embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_spirv.cpp)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${embedded}" "-DINPUTS=${FCOMB_EMBEDDED_SPV}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedSpirv.cmake
  DEPENDS ${FCOMB_EMBEDDED_SPV} ${PROJECT_SOURCE_DIR}/cmake/EmbedSpirv.cmake ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "embedding SPIR-V kernels"
  VERBATIM
)
add_library(fcomb_embedded_spirv STATIC ${embedded})
target_include_directories(fcomb_embedded_spirv PUBLIC ${PROJECT_SOURCE_DIR}/host)
target_link_libraries(fcomb_embedded_spirv PUBLIC fmt::fmt)
