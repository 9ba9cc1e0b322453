# The GLSL pack: library includes in include/fcomb/ (installed for engines), fcomb's own kernels in conform/.
set(FCOMB_GLSL_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include CACHE INTERNAL "fcomb GLSL include directory")

fcomb_add_spirv(fcomb_kernels_spirv FCOMB_KERNEL_SPV
  conform/evaluate.comp
  conform/evaluate_f16.comp
  INCLUDE_DIRS include
  OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/spirv
)

set(embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_spirv.cpp)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${embedded}" "-DINPUTS=${FCOMB_KERNEL_SPV}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedSpirv.cmake
  DEPENDS ${FCOMB_KERNEL_SPV} ${PROJECT_SOURCE_DIR}/cmake/EmbedSpirv.cmake
  COMMENT "embedding SPIR-V kernels"
  VERBATIM
)
add_library(fcomb_embedded_spirv STATIC ${embedded})
target_include_directories(fcomb_embedded_spirv PUBLIC ${PROJECT_SOURCE_DIR}/host)
target_link_libraries(fcomb_embedded_spirv PUBLIC fmt::fmt)
