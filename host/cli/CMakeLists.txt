# The commands: every library below is built by now (host/, host/bench, host/view); this folder only assembles
# them into the two executables (docs/architecture.md).

find_package(glm CONFIG REQUIRED)

# The render and compare commands' shared code (options, the compare run, the render JSON), kept out of the
# renderer's layers so none of them has a CLI dependency.
add_library(fcomb_render_cli STATIC render_options.cpp compare.cpp render_report.cpp)
target_link_libraries(fcomb_render_cli PUBLIC fcomb_render CLI11::CLI11 nlohmann_json::nlohmann_json PRIVATE fmt::fmt)

# The subcommands both executables have (devices, coeffs, conform, bench, isa) and the front end they share: no image,
# glTF or window library below them.
add_library(fcomb_cli_core STATIC
  app.cpp
  cmd_coeffs.cpp
  cmd_conform.cpp
  cmd_devices.cpp
  cmd_bench.cpp
  cmd_isa.cpp
  vulkan_session.cpp
  exit_codes.cpp
)
target_include_directories(fcomb_cli_core PUBLIC ${PROJECT_SOURCE_DIR}/host)
target_link_libraries(fcomb_cli_core PUBLIC fcomb_analysis fcomb_conform fcomb_bench fcomb_isa fcomb_io CLI11::CLI11 glm::glm)
# bench's default --assets (the fragment scenes) is the source tree's assets/.
target_compile_definitions(fcomb_cli_core PRIVATE FCOMB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# `fcomb --version` / `fcomb version`: the project's version and the commit configured from ("unknown" outside a
# git checkout). A new commit re-runs the configure step (the checkout's logs/HEAD), so the commit stays current.
set(FCOMB_COMMIT unknown)
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE fcomb_git_commit RESULT_VARIABLE fcomb_git_rc OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_QUIET)
  if(fcomb_git_rc EQUAL 0 AND fcomb_git_commit)
    set(FCOMB_COMMIT ${fcomb_git_commit})
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --absolute-git-dir WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                    OUTPUT_VARIABLE fcomb_git_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(EXISTS "${fcomb_git_dir}/logs/HEAD")
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${fcomb_git_dir}/logs/HEAD")
    endif()
  endif()
endif()
set_source_files_properties(app.cpp PROPERTIES COMPILE_DEFINITIONS
                            "FCOMB_VERSION=\"${PROJECT_VERSION}\";FCOMB_COMMIT=\"${FCOMB_COMMIT}\"")

# fcomb: every subcommand.
add_executable(fcomb
  main.cpp
  cmd_analyze.cpp
  cmd_render.cpp
  cmd_compare.cpp
  cmd_view.cpp
  cmd_export_brdf.cpp
  cmd_report.cpp
  render_setup.cpp
)
# `fcomb report` runs tools/report.py with the set-up's Python.
set_source_files_properties(cmd_report.cpp PROPERTIES COMPILE_DEFINITIONS FCOMB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The fragment bench needs the renderer: fcomb links the real one, fcomb-core the one that says it is absent
# (bench/fragment.hpp, fragment_available).
target_link_libraries(fcomb PRIVATE fcomb_cli_core fcomb_render_cli fcomb_bench fcomb_bench_fragment fcomb_view
                      fcomb_export)
# A GLSL error in the export templates fails the build of fcomb (host/export).
add_dependencies(fcomb fcomb_brdf_glsl)
# The one executable lives at build/fcomb so the README's commands stay short.
set_target_properties(fcomb PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# fcomb-core: the device checks for a bare GPU machine (tools/device-check.sh); build/fcomb-core beside fcomb.
add_executable(fcomb-core main_core.cpp)
target_link_libraries(fcomb-core PRIVATE fcomb_cli_core fcomb_bench fcomb_bench_no_fragment)
set_target_properties(fcomb-core PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The drop-in package: single-file GLSL, install rules, fcombConfig.cmake (docs/engine-integration.md).
include(${PROJECT_SOURCE_DIR}/cmake/fcombPackage.cmake)
