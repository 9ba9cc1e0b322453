# fcomb export-brdf: the files follow BRDF Explorer's format and compile as the Explorer compiles them
# (check_brdf.py), and the exported GLSL's in-shader coefficients match the host's double model
# (brdf_precision_test.cpp, on lavapipe).
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
add_test(NAME brdf_export_format COMMAND ${FCOMB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_brdf.py
         $<TARGET_FILE:fcomb> ${GLSLANG_VALIDATOR})

add_executable(fcomb_brdf_tests brdf_precision_test.cpp)
target_link_libraries(fcomb_brdf_tests PRIVATE fcomb_export fcomb::vk fmt::fmt GTest::gtest_main)
target_compile_definitions(fcomb_brdf_tests PRIVATE FCOMB_GLSLC="${GLSLC}" FCOMB_SPIRV_VAL="${SPIRV_VAL}")
fcomb_discover_vulkan_tests(fcomb_brdf_tests PREFIX "brdf." TIMEOUT 300)
