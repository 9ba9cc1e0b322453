# The drop-in package: the single-file GLSL builds, install rules and the CMake package config, so that an engine
# can `find_package(fcomb CONFIG)` and `target_link_libraries(app PRIVATE fcomb::fcomb)`.
# Included once, from the end of host/cli/CMakeLists.txt (after fcomb_models and the fcomb executable exist, before
# tests/ is configured, so the tests can name the generated files). Layout and usage: docs/engine-integration.md.
#
# Install layout (relative to the prefix; GNUInstallDirs):
#   include/fcomb/models/*.hpp, include/fcomb/gpu/{lobe,pieces}_params.hpp   the host library's headers
#   lib/libfcomb_models.a                                           the host library (links fmt)
#   lib/cmake/fcomb/fcombConfig.cmake, fcombConfigVersion.cmake, fcombTargets*.cmake
#   share/fcomb/glsl/fcomb/*.glsl                                   the GLSL pack (include root share/fcomb/glsl)
#   share/fcomb/glsl/fcomb.glsl, fcomb_f16.glsl                     the single-file builds (same directory)
#   bin/fcomb                                                       the CLI (`fcomb conform` on your driver)
#   share/doc/fcomb/*.md                                            docs/
include_guard(GLOBAL)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Python3 COMPONENTS Interpreter REQUIRED)

set(FCOMB_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/fcomb)
set(FCOMB_INSTALL_GLSLDIR ${CMAKE_INSTALL_DATADIR}/fcomb/glsl)
set(FCOMB_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/fcomb)

# --- Single-file GLSL: every include inlined once, no #version. -------------------------------------------------
set(FCOMB_GLSL_SOURCE_INCLUDE_DIR ${PROJECT_SOURCE_DIR}/shaders/include)
set(FCOMB_GLSL_SINGLE_DIR ${PROJECT_BINARY_DIR}/glsl)
set(FCOMB_GLSL_SINGLE_FILE ${FCOMB_GLSL_SINGLE_DIR}/fcomb.glsl)
set(FCOMB_GLSL_SINGLE_FILE_F16 ${FCOMB_GLSL_SINGLE_DIR}/fcomb_f16.glsl)
set(amalgamate ${PROJECT_SOURCE_DIR}/tools/amalgamate_glsl.py)
# fcomb.glsl: fcomb/fcomb.glsl (the pack's everything-include) first, then any library file it does not reach, so
# the single file holds every float32 function even before a new file is added to fcomb/fcomb.glsl. The float16
# files (*f16*.glsl, which need an extension) go to fcomb_f16.glsl.
file(GLOB fcomb_glsl_files CONFIGURE_DEPENDS RELATIVE ${FCOMB_GLSL_SOURCE_INCLUDE_DIR}
     ${FCOMB_GLSL_SOURCE_INCLUDE_DIR}/fcomb/*.glsl)
list(SORT fcomb_glsl_files)
set(fcomb_glsl_f32 fcomb/fcomb.glsl)
set(fcomb_glsl_f16)
foreach(f IN LISTS fcomb_glsl_files)
  if(f MATCHES "f16")
    list(APPEND fcomb_glsl_f16 ${f})
  elseif(NOT f STREQUAL "fcomb/fcomb.glsl")
    list(APPEND fcomb_glsl_f32 ${f})
  endif()
endforeach()
function(fcomb_amalgamate out)
  set(entries ${ARGN})
  list(TRANSFORM ARGN PREPEND ${FCOMB_GLSL_SOURCE_INCLUDE_DIR}/ OUTPUT_VARIABLE inputs)
  cmake_path(GET out FILENAME name)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${Python3_EXECUTABLE} ${amalgamate} --include-dir ${FCOMB_GLSL_SOURCE_INCLUDE_DIR} --output ${out}
            --depfile ${out}.d --version ${PROJECT_VERSION} ${entries}
    DEPENDS ${amalgamate} ${inputs}
    DEPFILE ${out}.d
    COMMENT "amalgamating the GLSL pack -> glsl/${name}"
    VERBATIM
  )
endfunction()
fcomb_amalgamate(${FCOMB_GLSL_SINGLE_FILE} ${fcomb_glsl_f32})
fcomb_amalgamate(${FCOMB_GLSL_SINGLE_FILE_F16} ${fcomb_glsl_f16})
add_custom_target(fcomb_glsl_single_file ALL DEPENDS ${FCOMB_GLSL_SINGLE_FILE} ${FCOMB_GLSL_SINGLE_FILE_F16})
# For tests/ (configured in another directory scope).
set(FCOMB_GLSL_SINGLE_FILE ${FCOMB_GLSL_SINGLE_FILE} CACHE INTERNAL "fcomb.glsl, the single-file GLSL build")
set(FCOMB_GLSL_SINGLE_FILE_F16 ${FCOMB_GLSL_SINGLE_FILE_F16} CACHE INTERNAL "fcomb_f16.glsl")
set(FCOMB_PYTHON ${Python3_EXECUTABLE} CACHE INTERNAL "Python 3 for the build-time tools")

# --- fcomb::fcomb: the host library as consumers see it. ----------------------------------------------------------
# host/CMakeLists.txt gives fcomb_models its source folder as a plain include directory; an exported target may
# only name it for the build tree, so keep it there and name the installed headers for the install tree (both
# include/ for <fcomb/models/model.hpp> and include/fcomb for the headers' own "models/model.hpp").
get_target_property(fcomb_models_includes fcomb_models INTERFACE_INCLUDE_DIRECTORIES)
set_property(TARGET fcomb_models PROPERTY INTERFACE_INCLUDE_DIRECTORIES
             "$<BUILD_INTERFACE:${fcomb_models_includes}>"
             "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>"
             "$<INSTALL_INTERFACE:${FCOMB_INSTALL_INCLUDEDIR}>")
set_target_properties(fcomb_models PROPERTIES EXPORT_NAME fcomb
                      FCOMB_GLSL_INCLUDE_DIR ${FCOMB_GLSL_SOURCE_INCLUDE_DIR})
# The same name inside this build (and for add_subdirectory / FetchContent users).
add_library(fcomb::fcomb ALIAS fcomb_models)

# --- Install rules. -----------------------------------------------------------------------------------------------
install(TARGETS fcomb_models EXPORT fcombTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT fcomb_development)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/host/models/ DESTINATION ${FCOMB_INSTALL_INCLUDEDIR}/models
        COMPONENT fcomb_development FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_SOURCE_DIR}/host/gpu/lobe_params.hpp ${PROJECT_SOURCE_DIR}/host/gpu/pieces_params.hpp DESTINATION ${FCOMB_INSTALL_INCLUDEDIR}/gpu
        COMPONENT fcomb_development)
install(DIRECTORY ${FCOMB_GLSL_SOURCE_INCLUDE_DIR}/fcomb DESTINATION ${FCOMB_INSTALL_GLSLDIR}
        COMPONENT fcomb_development FILES_MATCHING PATTERN "*.glsl")
install(FILES ${FCOMB_GLSL_SINGLE_FILE} ${FCOMB_GLSL_SINGLE_FILE_F16} DESTINATION ${FCOMB_INSTALL_GLSLDIR}
        COMPONENT fcomb_development)
install(TARGETS fcomb RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT fcomb_runtime)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT fcomb_development
        FILES_MATCHING PATTERN "*.md")

install(EXPORT fcombTargets NAMESPACE fcomb:: DESTINATION ${FCOMB_INSTALL_CMAKEDIR} COMPONENT fcomb_development)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/fcombConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/fcombConfig.cmake
  INSTALL_DESTINATION ${FCOMB_INSTALL_CMAKEDIR}
  PATH_VARS FCOMB_INSTALL_GLSLDIR FCOMB_INSTALL_INCLUDEDIR
)
# 0.x: a minor version may break the API, so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/fcombConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/fcombConfig.cmake ${PROJECT_BINARY_DIR}/cmake/fcombConfigVersion.cmake
        DESTINATION ${FCOMB_INSTALL_CMAKEDIR} COMPONENT fcomb_development)
