# fcomb view under Xvfb on lavapipe with validation: the window's pixels (swapchain read-back and an X server
# screenshot) against `fcomb render`, model / n switching and orbiting through real X input, exit codes.
add_executable(fcomb_view_image_diff image_diff.cpp)
target_link_libraries(fcomb_view_image_diff PRIVATE OpenImageIO::OpenImageIO)

add_test(NAME view_window COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view_test.sh $<TARGET_FILE:fcomb>
                                  $<TARGET_FILE:fcomb_view_image_diff> ${PROJECT_SOURCE_DIR}/assets/teapot.gltf
                                  $<TARGET_FILE:fcomb_make_test_scenes> ${PROJECT_SOURCE_DIR}/../shared/scenes/Cube/Cube.gltf)
set_tests_properties(view_window PROPERTIES ENVIRONMENT "${FCOMB_VK_TEST_ENV}" LABELS vulkan TIMEOUT 300)

# The key and camera logic and the table sRGB encoder, no window or device needed.
add_executable(fcomb_view_logic_tests viewer_logic_test.cpp srgb_encoder_test.cpp)
target_link_libraries(fcomb_view_logic_tests PRIVATE fcomb_view GTest::gtest_main)
gtest_discover_tests(fcomb_view_logic_tests TEST_PREFIX "view." DISCOVERY_TIMEOUT 60)
