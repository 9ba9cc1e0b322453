# fcomb_export: Disney BRDF Explorer files with the coefficients computed in GLSL from n (fcomb export-brdf).
# The GLSL templates live in shaders/export/ and are embedded into the library (cmake/EmbedText.cmake); the
# fcomb_brdf_glsl step compiles what the export emits from them, for every model and source, as BRDF Explorer
# does (#version 410, glslangValidator without -V), so a GLSL error fails the build of fcomb.
set(glsl_dir ${PROJECT_SOURCE_DIR}/shaders/export)
set(glsl
  ${glsl_dir}/brdf.glsl
  ${glsl_dir}/common.glsl
  ${glsl_dir}/connect_exact.glsl
  ${glsl_dir}/connect_paper_precise.glsl
  ${glsl_dir}/connect_paper_simplified.glsl
  ${glsl_dir}/cubic.glsl
  ${glsl_dir}/cubic_exact.glsl
  ${glsl_dir}/cubic_lobe.glsl
  ${glsl_dir}/cubic_paper_fit.glsl
  ${glsl_dir}/f_comb_minimax_lobe.glsl
  ${glsl_dir}/f_kv_lobe.glsl
)
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/export_glsl.cpp)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${embedded}" "-DINPUTS=${glsl}" -DFUNCTION=fcomb::brdf::export_glsl
          -DHEADER=export/export_glsl.hpp -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${glsl} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "embedding the export-brdf GLSL"
  VERBATIM
)
add_library(fcomb_export STATIC brdf_export.cpp ${embedded})
target_include_directories(fcomb_export PUBLIC ${PROJECT_SOURCE_DIR}/host)
target_link_libraries(fcomb_export PUBLIC fcomb_models PRIVATE fmt::fmt)
target_compile_definitions(fcomb_export PRIVATE FCOMB_VERSION="${PROJECT_VERSION}")

find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
add_executable(fcomb_brdf_glsl_check brdf_glsl_check.cpp)
target_link_libraries(fcomb_brdf_glsl_check PRIVATE fcomb_export fmt::fmt)
set(check_dir ${CMAKE_CURRENT_BINARY_DIR}/glsl_check)
set(stamp ${check_dir}/compiled.stamp)
add_custom_command(
  OUTPUT ${stamp}
  COMMAND fcomb_brdf_glsl_check ${GLSLANG_VALIDATOR} ${check_dir}
  COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
  DEPENDS fcomb_brdf_glsl_check
  COMMENT "compiling the export-brdf GLSL as BRDF Explorer does (#version 410)"
  VERBATIM
)
add_custom_target(fcomb_brdf_glsl DEPENDS ${stamp})
