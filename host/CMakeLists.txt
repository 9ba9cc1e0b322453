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
  gpu/lobe_block_json.cpp
  gpu/pieces_params.cpp
)
add_library(fcomb::models ALIAS fcomb_models)
target_include_directories(fcomb_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# nlohmann_json only inside this build: gpu/lobe_block_json (the `coeffs --json` block) is not installed, so the
# package's users do not need it.
target_link_libraries(fcomb_models PUBLIC fmt::fmt $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)

# fcomb_analysis: error metrics over c grids and the paper-claims reproduction.
# The committed benchmark (report/data/bench.json) and conformance run (conform.json) are embedded, so the error
# budget's default costs and measured GPU errors are those files' numbers, not copies of them (analysis/report_data.hpp).
set(fcomb_report_data ${CMAKE_CURRENT_BINARY_DIR}/report_data.cpp)
add_custom_command(
  OUTPUT ${fcomb_report_data}
  COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${fcomb_report_data}"
          "-DINPUTS=${PROJECT_SOURCE_DIR}/report/data/bench.json$<SEMICOLON>${PROJECT_SOURCE_DIR}/report/data/conform.json"
          -DFUNCTION=fcomb::report_data -DHEADER=analysis/report_data.hpp -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/report/data/bench.json ${PROJECT_SOURCE_DIR}/report/data/conform.json
          ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
          ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "embedding report/data/bench.json and conform.json"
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

# The renderer's layers, one library per job (docs/architecture.md): scene (glTF -> Scene, no Vulkan), shading
# (what to shade and how: plan, materials, shininess, lighting, camera; no Vulkan), image (FloatImage out: tone
# mapping, files, heatmaps, contact sheets, metrics; no Vulkan), render (the Vulkan renderer), and under all of them
# io (the one input-failure type, staged result files).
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

# fcomb_io: the one input-failure base type and staged, all-or-nothing result files (every subcommand's outputs).
add_library(fcomb_io STATIC io/output_files.cpp)
target_include_directories(fcomb_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fcomb_io PRIVATE fmt::fmt)

# fcomb_scene: glTF in, a validated Scene out (geometry, materials, decoded textures and their mips).
add_library(fcomb_scene STATIC
  scene/scene_loader.cpp
  scene/gltf_json_bounds.cpp
  scene/gltf_schema_check.cpp
  scene/mesh_validation.cpp
  scene/gltf_accessor.cpp
  scene/primitive_assembly.cpp
  scene/accessor_floats.cpp
  scene/gltf_attributes.cpp
  scene/gltf_materials.cpp
  scene/texture_decode.cpp
  scene/texture_mips.cpp
  scene/normal_generation.cpp
)
# libpng directly too: a palette image's indices are checked unexpanded (texture_decode.cpp), which OpenImageIO
# cannot do; it is OpenImageIO's own PNG library, so nothing new is installed.
find_package(PNG REQUIRED)
target_link_libraries(fcomb_scene PUBLIC fcomb_io glm::glm nlohmann_json::nlohmann_json
                      PRIVATE TinyGLTF::TinyGLTF OpenImageIO::OpenImageIO PNG::PNG fmt::fmt)

# fcomb_shading: a Scene and the options -> what the GPU is given (the ShadingPlan: one pipeline and coefficient block
# per (model, n) a scene uses), the lights and the camera.
add_library(fcomb_shading STATIC
  shading/material_features.cpp
  shading/shininess_mapping.cpp
  shading/shading_model.cpp
  shading/shading_plan.cpp
  shading/camera.cpp
  shading/lighting.cpp
)
target_link_libraries(fcomb_shading PUBLIC fcomb_scene fcomb_models fcomb_analysis glm::glm PRIVATE fmt::fmt)

# fcomb_image: FloatImage out: tone mapping, encoded files, heatmaps, labelled contact sheets, image metrics.
add_library(fcomb_image STATIC
  image/image_output.cpp
  image/text.cpp
  image/image_metrics.cpp
  image/heatmap.cpp
  image/contact_sheet.cpp
  image/srgb_encoder.cpp
  image/tone_mapping.cpp
)
target_link_libraries(fcomb_image PUBLIC fcomb_io glm::glm PRIVATE OpenImageIO::OpenImageIO fmt::fmt)
# The label font (image/text.hpp): one fixed path, Debian's fonts-dejavu-core (tools/setup.sh); nothing is bundled.
set(FCOMB_LABEL_FONT /usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf CACHE FILEPATH
    "TrueType font for image labels (contact sheets, heatmap legends, the viewer's overlay)")
set_source_files_properties(image/text.cpp PROPERTIES COMPILE_DEFINITIONS "FCOMB_LABEL_FONT=\"${FCOMB_LABEL_FONT}\"")

# fcomb_render: the headless Vulkan renderer (scene on the GPU, targets, pipelines, the frame) -> FloatImage.
add_library(fcomb_render STATIC
  render/render_targets.cpp
  render/gpu_textures.cpp
  render/gpu_scene.cpp
  render/renderer.cpp
  render/frame_setup.cpp
)
target_link_libraries(fcomb_render PUBLIC fcomb_shading fcomb_image fcomb::vk fcomb_embedded_spirv glm::glm
                      PRIVATE fmt::fmt)

# fcomb_export and fcomb export-brdf (BRDF Explorer files; GLSL from shaders/export/, compiled at build time).
add_subdirectory(export)
