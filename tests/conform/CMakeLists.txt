# The conformance harness on lavapipe, including kernels that are wrong on purpose.
fcomb_add_spirv(fcomb_conform_test_shaders FCOMB_CONFORM_TEST_SPV
  shaders/broken_no_cosine_clamp.comp
  shaders/broken_f_comb_two_cubic.comp
  shaders/broken_fast_pow_split_at_one.comp
  shaders/broken_fast_pow_no_exp2_floor.comp
  shaders/broken_no_result_clamp.comp
  shaders/broken_skips_writes.comp
  shaders/broken_pieces_off_by_one.comp
  shaders/broken_pieces_no_result_clamp.comp
  shaders/broken_brdf_fresnel4.comp
  shaders/broken_brdf_no_nl_cut.comp
  shaders/broken_brdf_no_cos4.comp
  shaders/broken_minimax_pp_one_segment.comp
  shaders/broken_minimax_pp_no_x2_term.comp
  INCLUDE_DIRS ${FCOMB_GLSL_INCLUDE_DIR}
  OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/shaders
)
add_executable(fcomb_conform_tests conform_test.cpp)
add_dependencies(fcomb_conform_tests fcomb_conform_test_shaders)
target_link_libraries(fcomb_conform_tests PRIVATE fcomb_conform GTest::gtest_main)
target_compile_definitions(fcomb_conform_tests PRIVATE FCOMB_CONFORM_TEST_SPIRV_DIR="${CMAKE_CURRENT_BINARY_DIR}/shaders")
fcomb_discover_vulkan_tests(fcomb_conform_tests PREFIX "conform." TIMEOUT 600)
target_include_directories(fcomb_conform_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
