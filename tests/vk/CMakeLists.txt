# GoogleTest suite for fcomb::vk; runs on lavapipe with validation (and synchronization validation) on.
include(GoogleTest)

fcomb_add_spirv(fcomb_vk_test_shaders FCOMB_VK_TEST_SPV
  shaders/scale.comp
  shaders/fp16_arith.comp
  shaders/fp16_storage.comp
  OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/shaders
)

add_executable(fcomb_vk_tests
  test_compute.cpp
  test_devices.cpp
  test_fp16.cpp
  test_spirv.cpp
  test_timestamps.cpp
  test_validation.cpp
)
add_dependencies(fcomb_vk_tests fcomb_vk_test_shaders)
target_link_libraries(fcomb_vk_tests PRIVATE fcomb::vk GTest::gtest_main)
target_compile_definitions(fcomb_vk_tests PRIVATE FCOMB_VK_TEST_SPIRV_DIR="${CMAKE_CURRENT_BINARY_DIR}/shaders")

# Pin the loader to lavapipe so results do not depend on whatever GPU the host has.
set(FCOMB_VK_LAVAPIPE_ICD /usr/share/vulkan/icd.d/lvp_icd.x86_64.json CACHE FILEPATH
    "lavapipe ICD manifest the Vulkan tests run on")
set(FCOMB_VK_TEST_ENV
  VK_DRIVER_FILES=${FCOMB_VK_LAVAPIPE_ICD}
  VK_ICD_FILENAMES=${FCOMB_VK_LAVAPIPE_ICD}
  MESA_SHADER_CACHE_DISABLE=true
  NODEVICE_SELECT=1
)
gtest_discover_tests(fcomb_vk_tests
  TEST_PREFIX "vk."
  DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "${FCOMB_VK_TEST_ENV}" LABELS vulkan TIMEOUT 300
)
