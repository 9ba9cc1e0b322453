# fcomb_view: the live viewer (fcomb view) - a GLFW window over the offscreen renderer, presented through the
# swapchain classes of the one Vulkan layer.
find_package(glfw3 3.3 CONFIG REQUIRED)
add_library(fcomb_view STATIC
  orbit_camera.cpp
  viewer_state.cpp
  overlay.cpp
  window.cpp
  presenter.cpp
  viewer.cpp
)
target_include_directories(fcomb_view PUBLIC ${PROJECT_SOURCE_DIR}/host)
target_link_libraries(fcomb_view PUBLIC fcomb_render fcomb::vk PRIVATE glfw fmt::fmt)
