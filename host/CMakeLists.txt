# fcomb_models: the double-precision reference of every lobe model and the host-side coefficient code.
add_library(fcomb_models STATIC
  models/domain.cpp
  models/coeff_source.cpp
  models/cubic.cpp
  models/f_kub.cpp
  models/f_kub2.cpp
  models/connect.cpp
  models/f_comb.cpp
  models/model.cpp
  models/remez.cpp
  models/f_comb_minimax.cpp
  models/f_comb_minimax_pp.cpp
  models/f_pieces.cpp
  models/cook_torrance.cpp
  models/low_abc.cpp
  models/roughness_mapping.cpp
  gpu/lobe_params.cpp
  gpu/pieces_params.cpp
)
add_library(fcomb::models ALIAS fcomb_models)
target_include_directories(fcomb_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fcomb_models PUBLIC fmt::fmt)

# fcomb_analysis: error metrics over c grids and the paper-claims reproduction.
# The committed benchmark (report/data/bench.json) is embedded, so the error budget's default costs are that file's
# numbers, not a copy of them (analysis/report_data.hpp).
set(fcomb_report_data ${CMAKE_CURRENT_BINARY_DIR}/report_data.cpp)
add_custom_command(
  OUTPUT ${fcomb_report_data}
  COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${fcomb_report_data}" "-DINPUTS=${PROJECT_SOURCE_DIR}/report/data/bench.json"
          -DFUNCTION=fcomb::report_data -DHEADER=analysis/report_data.hpp -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/report/data/bench.json ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
          ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "embedding report/data/bench.json"
  VERBATIM
)
add_library(fcomb_analysis STATIC
  ${fcomb_report_data}
  analysis/error_metrics.cpp
  analysis/paper_claims.cpp
  analysis/sweep.cpp
  analysis/source_distance.cpp
  analysis/report_tables.cpp
  analysis/error_budget.cpp
)
target_include_directories(fcomb_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fcomb_analysis PUBLIC fcomb_models nlohmann_json::nlohmann_json)

# The one thin Vulkan layer shared by the conformance harness, the renderer and the benchmark.
add_subdirectory(vk)

# fcomb_conform: the GPU-vs-CPU conformance harness.
add_library(fcomb_conform STATIC
  conform/grid.cpp
  conform/variants.cpp
  conform/tolerance.cpp
  conform/harness.cpp
  conform/report.cpp
)
target_include_directories(fcomb_conform PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fcomb_conform PUBLIC fcomb_analysis fcomb::vk fcomb_embedded_spirv)

# fcomb_render: glTF loading, the headless Vulkan renderer and the image comparison tools (fcomb render / compare).
find_package(TinyGLTF CONFIG REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)
# Debian's OpenImageIO package names /usr/include/opencv4 in its target without depending on OpenCV; drop the
# non-existent folder so configuring does not fail on machines without libopencv-dev.
foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(dirs OpenImageIO::OpenImageIO ${prop})
  if(dirs)
    list(FILTER dirs EXCLUDE REGEX "opencv")
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${prop} "${dirs}")
  endif()
endforeach()
# Global, so tests (tests/view's image diff) link this corrected target instead of finding a broken one again.
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES IMPORTED_GLOBAL TRUE)
find_package(glm CONFIG REQUIRED)
add_library(fcomb_render STATIC
  render/scene_loader.cpp
  render/gltf_json_bounds.cpp
  render/gltf_schema_check.cpp
  render/mesh_validation.cpp
  render/gltf_accessor.cpp
  render/primitive_assembly.cpp
  render/accessor_floats.cpp
  render/gltf_attributes.cpp
  render/gltf_materials.cpp
  render/texture_decode.cpp
  render/texture_mips.cpp
  render/gpu_textures.cpp
  render/material_features.cpp
  render/normal_generation.cpp
  render/shininess_mapping.cpp
  render/shading_model.cpp
  render/shading_plan.cpp
  render/camera.cpp
  render/lighting.cpp
  render/render_targets.cpp
  render/gpu_scene.cpp
  render/renderer.cpp
  render/image_output.cpp
  render/frame_setup.cpp
  render/render_report.cpp
  render/text.cpp
  render/image_metrics.cpp
  render/heatmap.cpp
  render/contact_sheet.cpp
  render/srgb_encoder.cpp
  render/tone_mapping.cpp
  render/compare.cpp
)
target_include_directories(fcomb_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The label font (render/text.hpp): one fixed path, Debian's fonts-dejavu-core (tools/setup.sh); nothing is bundled.
set(FCOMB_LABEL_FONT /usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf CACHE FILEPATH
    "TrueType font for image labels (contact sheets, heatmap legends, the viewer's overlay)")
set_source_files_properties(render/text.cpp PROPERTIES COMPILE_DEFINITIONS "FCOMB_LABEL_FONT=\"${FCOMB_LABEL_FONT}\"")
target_link_libraries(fcomb_render PUBLIC fcomb_models fcomb_analysis fcomb::vk fcomb_embedded_spirv glm::glm
                      nlohmann_json::nlohmann_json PRIVATE TinyGLTF::TinyGLTF OpenImageIO::OpenImageIO)
# The CLI11 options render and compare share, kept out of fcomb_render so the library has no CLI dependency.
add_library(fcomb_render_cli STATIC render/cli_options.cpp)
target_link_libraries(fcomb_render_cli PUBLIC fcomb_render CLI11::CLI11)

# Staged, all-or-nothing result files (every subcommand's outputs); its own library so it is unit-tested.
add_library(fcomb_outputs STATIC cli/output_files.cpp)
target_include_directories(fcomb_outputs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fcomb_outputs PRIVATE fmt::fmt)

# The subcommands both executables have (devices, coeffs, conform, bench) and the front end they share: no image,
# glTF or window library below them.
add_library(fcomb_cli_core STATIC
  cli/app.cpp
  cli/cmd_coeffs.cpp
  cli/cmd_conform.cpp
  cli/cmd_devices.cpp
  cli/cmd_bench.cpp
  cli/vulkan_session.cpp
  cli/exit_codes.cpp
)
target_include_directories(fcomb_cli_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fcomb_cli_core PUBLIC fcomb_analysis fcomb_conform fcomb_bench fcomb_outputs CLI11::CLI11 glm::glm)
# bench's default --assets (the fragment scenes) is the source tree's assets/.
target_compile_definitions(fcomb_cli_core PRIVATE FCOMB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(fcomb
  cli/main.cpp
  cli/cmd_analyze.cpp
  cli/cmd_render.cpp
  cli/cmd_compare.cpp
  cli/render_setup.cpp
)
target_link_libraries(fcomb PRIVATE fcomb_cli_core fcomb_render_cli)
# The one executable lives at build/fcomb so the README's commands stay short.
set_target_properties(fcomb PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# fcomb-core: the device checks for a bare GPU machine (tools/device-check.sh); build/fcomb-core beside fcomb.
add_executable(fcomb-core cli/main_core.cpp)
target_link_libraries(fcomb-core PRIVATE fcomb_cli_core)
set_target_properties(fcomb-core PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# fcomb_export and fcomb export-brdf (BRDF Explorer files; GLSL from shaders/export/, compiled at build time).
add_subdirectory(export)

# The drop-in package: single-file GLSL, install rules, fcombConfig.cmake (docs/engine-integration.md).
include(${PROJECT_SOURCE_DIR}/cmake/fcombPackage.cmake)
