# The GLSL library: compiles standalone for Vulkan GLSL 450 and GLSL ES 3.10, ids agree with the catalogue.
add_test(NAME glsl_library COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_library.sh ${GLSLC} ${FCOMB_GLSL_INCLUDE_DIR})

add_executable(fcomb_glsl_tests glsl_ids_test.cpp)
target_link_libraries(fcomb_glsl_tests PRIVATE fcomb_models fcomb_bench GTest::gtest_main)
target_compile_definitions(fcomb_glsl_tests PRIVATE FCOMB_GLSL_LIBRARY_DIR="${FCOMB_GLSL_INCLUDE_DIR}/fcomb"
                           FCOMB_BENCH_MODELS_GLSL="${PROJECT_SOURCE_DIR}/shaders/bench/bench_models.glsl")
gtest_discover_tests(fcomb_glsl_tests DISCOVERY_TIMEOUT 60)
