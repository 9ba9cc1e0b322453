# The benchmark's kernels: throughput (timed) and one optimised single-model kernel per model (op counts).
fcomb_add_spirv(fcomb_bench_kernels_spirv FCOMB_BENCH_SPV
  throughput.comp
  throughput_f16.comp
  throughput_pieces.comp
  throughput_pp.comp
  INCLUDE_DIRS ${FCOMB_GLSL_INCLUDE_DIR} .
  OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/spirv
)

# Op counts: the model is a compile-time constant and glslc -O folds everything else away. One kernel per GLSL
# model or bench id (the #defines; cmake/GlslModelIds.cmake).
include(${PROJECT_SOURCE_DIR}/cmake/GlslModelIds.cmake)
file(GLOB fcomb_glsl_library CONFIGURE_DEPENDS ${FCOMB_GLSL_INCLUDE_DIR}/fcomb/*.glsl)
fcomb_glsl_model_ids(FCOMB_OPCOUNT_MODELS ${fcomb_glsl_library} ${CMAKE_CURRENT_SOURCE_DIR}/bench_models.glsl)
foreach(id IN LISTS FCOMB_OPCOUNT_MODELS)
  set(spv ${CMAKE_CURRENT_BINARY_DIR}/spirv/opcount_${id}.spv)
  add_custom_command(
    OUTPUT ${spv}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/spirv
    COMMAND ${GLSLC} --target-env=vulkan1.1 -O -DOPCOUNT_MODEL=${id} -I ${FCOMB_GLSL_INCLUDE_DIR}
            -I ${CMAKE_CURRENT_SOURCE_DIR} -MD -MF ${spv}.d -MT ${spv} -o ${spv}.tmp ${CMAKE_CURRENT_SOURCE_DIR}/opcount.comp
    COMMAND ${SPIRV_VAL} --target-env vulkan1.1 ${spv}.tmp
    COMMAND ${CMAKE_COMMAND} -E rename ${spv}.tmp ${spv}
    MAIN_DEPENDENCY ${CMAKE_CURRENT_SOURCE_DIR}/opcount.comp
    DEPFILE ${spv}.d
    COMMENT "glslc -O opcount model ${id}"
    VERBATIM
  )
  list(APPEND FCOMB_BENCH_SPV ${spv})
endforeach()

set(embedded ${CMAKE_CURRENT_BINARY_DIR}/bench_spirv.cpp)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${embedded}" "-DINPUTS=${FCOMB_BENCH_SPV}" -DFUNCTION=bench_spirv
          -DHEADER=bench/bench_spirv.hpp -P ${PROJECT_SOURCE_DIR}/cmake/EmbedSpirv.cmake
  DEPENDS ${FCOMB_BENCH_SPV} ${PROJECT_SOURCE_DIR}/cmake/EmbedSpirv.cmake ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "embedding benchmark SPIR-V"
  VERBATIM
)
add_library(fcomb_bench_spirv STATIC ${embedded})
target_include_directories(fcomb_bench_spirv PUBLIC ${PROJECT_SOURCE_DIR}/host)
target_link_libraries(fcomb_bench_spirv PUBLIC fmt::fmt)
