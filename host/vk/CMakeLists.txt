# fcomb::vk — the one thin RAII layer over the Vulkan C API shared by conformance, renderer and benchmark.
find_package(Vulkan REQUIRED)

include(${CMAKE_CURRENT_LIST_DIR}/FcombSpirv.cmake)

add_library(fcomb_vk STATIC
  src/buffer.cpp
  src/commands.cpp
  src/device.cpp
  src/error.cpp
  src/graphics_pipeline.cpp
  src/image.cpp
  src/instance.cpp
  src/physical_device.cpp
  src/pipeline.cpp
  src/pipeline_layout.cpp
  src/queries.cpp
  src/render_pass.cpp
  src/sampler.cpp
  src/semaphore.cpp
  src/shader.cpp
  src/surface.cpp
  src/swapchain.cpp
)
add_library(fcomb::vk ALIAS fcomb_vk)
target_include_directories(fcomb_vk PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fcomb_vk PUBLIC Vulkan::Vulkan)
target_compile_features(fcomb_vk PUBLIC cxx_std_20)
