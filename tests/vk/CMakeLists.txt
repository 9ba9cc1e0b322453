# GoogleTest suite for fcomb::vk; runs on lavapipe with validation (and synchronization validation) on.
include(GoogleTest)

fcomb_add_spirv(fcomb_vk_test_shaders FCOMB_VK_TEST_SPV
  shaders/scale.comp
  shaders/fp16_arith.comp
  shaders/fp16_storage.comp
  shaders/flat.vert
  shaders/flat.frag
  OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/shaders
)

add_executable(fcomb_vk_tests
  test_compute.cpp
  test_devices.cpp
  test_extensions.cpp
  test_fp16.cpp
  test_graphics.cpp
  test_spirv.cpp
  test_timestamps.cpp
  test_validation.cpp
)
add_dependencies(fcomb_vk_tests fcomb_vk_test_shaders)
target_link_libraries(fcomb_vk_tests PRIVATE fcomb::vk GTest::gtest_main)
target_compile_definitions(fcomb_vk_tests PRIVATE FCOMB_VK_TEST_SPIRV_DIR="${CMAKE_CURRENT_BINARY_DIR}/shaders")

fcomb_discover_vulkan_tests(fcomb_vk_tests PREFIX "vk." TIMEOUT 300)
