# cmake -DOUTPUT=<file.cpp> -DINPUTS=<a.glsl;b.json> -DFUNCTION=<namespace::name> -DHEADER=<path> -P EmbedText.cmake
# Writes one C++ file holding every input file's bytes and <FUNCTION>(name) -> std::string_view (declared in
# HEADER), so the executable carries its GLSL templates and committed data instead of raw strings no compiler
# checks. The loop is EmbedFiles.cmake's, shared with EmbedSpirv.cmake.
set(KIND text)
include(${CMAKE_CURRENT_LIST_DIR}/EmbedFiles.cmake)
