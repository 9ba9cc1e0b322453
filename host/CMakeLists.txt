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
  gpu/lobe_params.cpp
)
add_library(fcomb::models ALIAS fcomb_models)
target_include_directories(fcomb_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fcomb_models PUBLIC fmt::fmt)

# fcomb_analysis: error metrics over c grids and the paper-claims reproduction.
add_library(fcomb_analysis STATIC
  analysis/error_metrics.cpp
  analysis/paper_claims.cpp
  analysis/sweep.cpp
  analysis/source_distance.cpp
  analysis/report_tables.cpp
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

add_executable(fcomb
  cli/main.cpp
  cli/cmd_coeffs.cpp
  cli/cmd_analyze.cpp
  cli/cmd_conform.cpp
  cli/cmd_devices.cpp
  cli/output_files.cpp
  cli/vulkan_session.cpp
)
target_link_libraries(fcomb PRIVATE fcomb_analysis fcomb_conform CLI11::CLI11)
# The one executable lives at build/fcomb so the README's commands stay short.
set_target_properties(fcomb PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
