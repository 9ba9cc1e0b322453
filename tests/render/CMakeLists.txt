# fcomb render / compare on lavapipe with validation on: CPU-shaded sphere reference, every model, determinism,
# malformed input, the compare outputs.
include(GoogleTest)

add_library(fcomb_render_test_scenes STATIC test_scenes.cpp test_textured_scenes.cpp)
target_link_libraries(fcomb_render_test_scenes PUBLIC nlohmann_json::nlohmann_json)

add_executable(fcomb_make_test_scenes make_test_scenes.cpp)
target_link_libraries(fcomb_make_test_scenes PRIVATE fcomb_render_test_scenes)

add_executable(fcomb_render_tests
  sphere_reference_test.cpp
  models_render_test.cpp
  scene_loader_test.cpp
  geometry_loader_test.cpp
  gltf_json_bounds_test.cpp
  image_tools_test.cpp
  tone_mapping_test.cpp
  highlight_metrics_test.cpp
  texture_render_test.cpp
)
target_link_libraries(fcomb_render_tests PRIVATE fcomb_render fcomb_render_cli fcomb_render_test_scenes GTest::gtest_main)
target_include_directories(fcomb_render_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # lavapipe_fixture.hpp
# The shared glTF sample Cube beside the checkout (not part of the project): its test skips when it is absent.
target_compile_definitions(fcomb_render_tests PRIVATE
  FCOMB_SHARED_CUBE="${PROJECT_SOURCE_DIR}/../shared/scenes/Cube/Cube.gltf")
fcomb_discover_vulkan_tests(fcomb_render_tests PREFIX "render." TIMEOUT 300)

# The render and compare commands end to end: exit codes, one-line errors, determinism, compare outputs.
add_test(NAME render_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_cli_test.sh $<TARGET_FILE:fcomb>
                                 $<TARGET_FILE:fcomb_make_test_scenes> ${PROJECT_SOURCE_DIR}/assets)
set_tests_properties(render_cli PROPERTIES ENVIRONMENT "${FCOMB_VK_TEST_ENV}" LABELS vulkan TIMEOUT 300)

# The default exposure and tone map keep the bundled scenes and a white box from clipping; the clipped shares
# without a tone map are docs/rendering.md's table.
add_test(NAME render_clipping COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/clipping_test.sh $<TARGET_FILE:fcomb>
                                      ${PROJECT_SOURCE_DIR}/assets ${PROJECT_SOURCE_DIR}/docs/rendering.md
                                      ${CMAKE_CURRENT_SOURCE_DIR}/make_white_box.py)
set_tests_properties(render_clipping PROPERTIES ENVIRONMENT "${FCOMB_VK_TEST_ENV}" LABELS vulkan TIMEOUT 300)
