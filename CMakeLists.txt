cmake_minimum_required(VERSION 3.25)
project(fcomb VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(FCOMB_BUILD_TESTS "Build the GoogleTest suite" ON)

find_package(fmt CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Werror=switch)

# Double-precision references, coefficient sources, the paper analysis, the Vulkan layer and the commands.
add_subdirectory(host)
# The GLSL pack and fcomb's kernels (compiled to SPIR-V and embedded in the executable).
add_subdirectory(shaders)
add_subdirectory(shaders/bench)
add_subdirectory(host/bench)
# Compile-only: the pipelines above created without memory, for drivers that compile but cannot run (docs/gpu-isa.md).
add_subdirectory(host/isa)
add_subdirectory(host/view)
# The executables, from all the libraries above.
add_subdirectory(host/cli)

if(FCOMB_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  # Pin the loader to lavapipe so results do not depend on whatever GPU the host has.
  set(FCOMB_VK_LAVAPIPE_ICD /usr/share/vulkan/icd.d/lvp_icd.x86_64.json CACHE FILEPATH
      "lavapipe ICD manifest the Vulkan tests run on")
  set(FCOMB_VK_TEST_ENV
    VK_DRIVER_FILES=${FCOMB_VK_LAVAPIPE_ICD}
    VK_ICD_FILENAMES=${FCOMB_VK_LAVAPIPE_ICD}
    MESA_SHADER_CACHE_DISABLE=true
    NODEVICE_SELECT=1
  )
  include(${PROJECT_SOURCE_DIR}/cmake/FcombVulkanTests.cmake)
  add_subdirectory(tests)
  add_subdirectory(tests/bench)
endif()
