# fcomb_add_spirv(<target> <out_var> <source>...
#                 [INCLUDE_DIRS <dir>...] [DEFINES <NAME[=VALUE]>...] [OPTIONS <glslc flag>...]
#                 [TARGET_ENV <env>] [OUTPUT_DIR <dir>])
#
# Compiles each GLSL source with glslc (stage from the extension: .comp, .vert, .frag, ...) to
# <OUTPUT_DIR>/<file name>.spv (default OUTPUT_DIR: ${CMAKE_CURRENT_BINARY_DIR}/spirv), validates it with
# spirv-val, and adds custom target <target> that builds them all. <out_var> receives the .spv paths.
# Relative sources and INCLUDE_DIRS are taken from the current source dir, a relative OUTPUT_DIR from the
# current binary dir. TARGET_ENV defaults to vulkan1.1. Header dependencies come from glslc's depfile (-MD -MF), so editing an
# #include'd file rebuilds its users. The .spv only appears after spirv-val passes, so a failed
# validation never leaves an up-to-date-looking output behind.
# Compiling one source twice with different DEFINES needs two calls with different OUTPUT_DIRs.

include_guard(GLOBAL)

find_program(GLSLC glslc REQUIRED)
find_program(SPIRV_VAL spirv-val REQUIRED)

function(fcomb_add_spirv TARGET_NAME OUT_VAR)
  cmake_parse_arguments(PARSE_ARGV 2 ARG "" "TARGET_ENV;OUTPUT_DIR" "INCLUDE_DIRS;DEFINES;OPTIONS")
  set(sources ${ARG_UNPARSED_ARGUMENTS})
  if(NOT sources)
    message(FATAL_ERROR "fcomb_add_spirv(${TARGET_NAME}): no sources")
  endif()
  if(NOT ARG_TARGET_ENV)
    set(ARG_TARGET_ENV vulkan1.1)
  endif()
  if(NOT ARG_OUTPUT_DIR)
    set(ARG_OUTPUT_DIR spirv)
  endif()
  cmake_path(ABSOLUTE_PATH ARG_OUTPUT_DIR BASE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} NORMALIZE)

  set(flags --target-env=${ARG_TARGET_ENV} ${ARG_OPTIONS})
  foreach(dir IN LISTS ARG_INCLUDE_DIRS)
    cmake_path(ABSOLUTE_PATH dir BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} NORMALIZE OUTPUT_VARIABLE dir)
    list(APPEND flags -I ${dir})
  endforeach()
  foreach(def IN LISTS ARG_DEFINES)
    list(APPEND flags -D${def})
  endforeach()

  set(outputs)
  set(names)
  foreach(src IN LISTS sources)
    cmake_path(ABSOLUTE_PATH src BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} NORMALIZE OUTPUT_VARIABLE src_abs)
    cmake_path(GET src_abs FILENAME name)
    if(name IN_LIST names)
      message(FATAL_ERROR "fcomb_add_spirv(${TARGET_NAME}): two sources named ${name}")
    endif()
    list(APPEND names ${name})
    set(spv ${ARG_OUTPUT_DIR}/${name}.spv)
    add_custom_command(
      OUTPUT ${spv}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${ARG_OUTPUT_DIR}
      # -MT names the final file: Ninja rejects a depfile whose target differs from the rule's output.
      COMMAND ${GLSLC} ${flags} -MD -MF ${spv}.d -MT ${spv} -o ${spv}.tmp ${src_abs}
      COMMAND ${SPIRV_VAL} --target-env ${ARG_TARGET_ENV} ${spv}.tmp
      COMMAND ${CMAKE_COMMAND} -E rename ${spv}.tmp ${spv}
      MAIN_DEPENDENCY ${src_abs}
      DEPFILE ${spv}.d
      COMMENT "glslc ${name} -> ${name}.spv (${ARG_TARGET_ENV})"
      VERBATIM
    )
    list(APPEND outputs ${spv})
  endforeach()

  add_custom_target(${TARGET_NAME} DEPENDS ${outputs})
  set(${OUT_VAR} ${outputs} PARENT_SCOPE)
endfunction()
