# cmake -DOUTPUT=<file.cpp> -DINPUTS=<a.spv;b.spv> [-DFUNCTION=name] [-DHEADER=path] -P EmbedSpirv.cmake
# Writes one C++ file holding every SPIR-V binary as uint32_t words and fcomb::gpu::<FUNCTION>(name) (default
# embedded_spirv, declared in HEADER, default gpu/embedded_spirv.hpp), so the fcomb executable runs from anywhere
# without shader files beside it. The loop is EmbedFiles.cmake's, shared with EmbedText.cmake.
if(NOT FUNCTION)
  set(FUNCTION embedded_spirv)
endif()
if(NOT HEADER)
  set(HEADER gpu/embedded_spirv.hpp)
endif()
set(FUNCTION fcomb::gpu::${FUNCTION})
set(KIND spirv)
include(${CMAKE_CURRENT_LIST_DIR}/EmbedFiles.cmake)
