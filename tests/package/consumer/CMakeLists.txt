# An engine's use of an installed fcomb (docs/engine-integration.md quotes this file):
#   cmake -S consumer -B build -DCMAKE_PREFIX_PATH=<fcomb prefix> && cmake --build build && build/consumer
cmake_minimum_required(VERSION 3.25)
project(fcomb_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# fcomb::fcomb (the host library: coefficients and the std140 block) and the GLSL paths. fmt, which the static
# library links, is found by fcomb's package config.
find_package(fcomb 0.1 CONFIG REQUIRED)
message(STATUS "fcomb ${fcomb_VERSION}: GLSL include root ${fcomb_GLSL_INCLUDE_DIR}, single file ${fcomb_GLSL_SINGLE_FILE}")

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE fcomb::fcomb)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(consumer PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror)
endif()

# The shaders: one through the include root (#include "fcomb/specular.glsl"), one through the single file
# (#include "fcomb.glsl", no include tree needed). The same property is on the target, for tools that only
# see targets.
get_target_property(glsl_root fcomb::fcomb FCOMB_GLSL_INCLUDE_DIR)
find_program(GLSLC glslc REQUIRED)
set(spirv)
foreach(shader specular.comp single_file.comp pieces.comp)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${shader}.spv)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${GLSLC} --target-env=vulkan1.1 -I ${glsl_root} -o ${out} ${CMAKE_CURRENT_SOURCE_DIR}/${shader}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${shader}
    COMMENT "glslc ${shader} (fcomb GLSL from ${glsl_root})"
    VERBATIM
  )
  list(APPEND spirv ${out})
endforeach()
add_custom_target(consumer_shaders ALL DEPENDS ${spirv})
