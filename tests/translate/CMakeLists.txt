# SPIRV-Cross: fcomb's GLSL, with the model as a specialization constant, translated to HLSL, MSL and GLSL ES.
find_program(SPIRV_CROSS spirv-cross REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
add_test(NAME glsl_translate COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_translate.sh ${GLSLC} ${SPIRV_CROSS}
         ${GLSLANG_VALIDATOR} ${PROJECT_SOURCE_DIR}/shaders/include ${CMAKE_CURRENT_SOURCE_DIR})
