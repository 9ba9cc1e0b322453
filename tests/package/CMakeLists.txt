# The drop-in package: the single-file GLSL builds compile without include paths (Vulkan GLSL 450, GLSL ES 3.10 and
# 3.00, float16; each library file as GLSL ES 3.00, ES 1.00 refused), and an example engine project builds and runs against a fresh `cmake --install`.
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
add_test(NAME glsl_single_file COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_single_file.sh ${GLSLANG_VALIDATOR}
         ${FCOMB_GLSL_SINGLE_FILE} ${FCOMB_GLSL_SINGLE_FILE_F16} ${PROJECT_SOURCE_DIR}/shaders/include ${FCOMB_PYTHON})

add_test(NAME package_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer_test
          -DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DGENERATOR=${CMAKE_GENERATOR}
          -DCXX=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(package_consumer PROPERTIES TIMEOUT 300)
