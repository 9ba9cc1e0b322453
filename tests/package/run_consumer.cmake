# cmake -DBUILD_DIR=<fcomb build> -DWORK=<scratch> -DCONSUMER=<consumer source> -DGENERATOR=<generator>
#       -DCXX=<compiler> -P run_consumer.cmake
# A fresh `cmake --install` into WORK/prefix, the installed layout checked, then the consumer project configured
# against it (find_package(fcomb CONFIG) through CMAKE_PREFIX_PATH only), built (C++ and the glslc-compiled
# shaders) and run.
file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

# The documented layout (docs/engine-integration.md); the library directory is GNUInstallDirs' choice.
file(GLOB_RECURSE archive RELATIVE ${prefix} ${prefix}/*/libfcomb_models.a)
file(GLOB_RECURSE config RELATIVE ${prefix} ${prefix}/*/cmake/fcomb/fcombConfig.cmake)
if(NOT archive OR NOT config)
  message(FATAL_ERROR "install lacks libfcomb_models.a or fcombConfig.cmake")
endif()
foreach(f include/fcomb/models/model.hpp include/fcomb/models/domain.hpp include/fcomb/gpu/lobe_params.hpp include/fcomb/gpu/pieces_params.hpp
          share/fcomb/glsl/fcomb/specular.glsl share/fcomb/glsl/fcomb/lobe.glsl share/fcomb/glsl/fcomb/f16.glsl
          share/fcomb/glsl/fcomb.glsl share/fcomb/glsl/fcomb_f16.glsl bin/fcomb share/doc/fcomb/engine-integration.md)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "install lacks ${f}")
  endif()
endforeach()
get_filename_component(config_dir ${prefix}/${config} DIRECTORY)
foreach(f fcombConfigVersion.cmake fcombTargets.cmake)
  if(NOT EXISTS ${config_dir}/${f})
    message(FATAL_ERROR "install lacks ${config_dir}/${f}")
  endif()
endforeach()
# Nothing of the build or source tree leaks into the installed package files.
file(GLOB package_files ${config_dir}/*.cmake)
foreach(f IN LISTS package_files)
  file(READ ${f} text)
  string(FIND "${text}" "${BUILD_DIR}" at_build)
  if(NOT at_build EQUAL -1)
    message(FATAL_ERROR "${f} names the build tree ${BUILD_DIR}")
  endif()
endforeach()

run("configuring the consumer" ${CMAKE_COMMAND} -S ${CONSUMER} -B ${WORK}/build -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release)
string(FIND "${last_output}" "GLSL include root ${prefix}/share/fcomb/glsl" found)
if(found EQUAL -1)
  message(FATAL_ERROR "fcomb_GLSL_INCLUDE_DIR does not point into the prefix:\n${last_output}")
endif()
run("building the consumer" ${CMAKE_COMMAND} --build ${WORK}/build)
foreach(spv specular.comp.spv single_file.comp.spv pieces.comp.spv)
  if(NOT EXISTS ${WORK}/build/${spv})
    message(FATAL_ERROR "the consumer build did not compile ${spv}")
  endif()
endforeach()
run("running the consumer" ${WORK}/build/consumer)
message(STATUS "${last_output}")
string(FIND "${last_output}" "consumer: ok" ok)
if(ok EQUAL -1)
  message(FATAL_ERROR "the consumer did not report ok")
endif()
