# fcomb_glsl_model_ids(<out-var> <glsl-file>...): the numbers of every `#define FCOMB_MODEL_<NAME> <id>` and
# `#define FCOMB_BENCH_<NAME> <id>` in the files, sorted. The GLSL #defines are the ids' one written form on the
# shader side (the C++ side is host/models/catalogue.hpp; tests/glsl/glsl_ids_test.cpp checks they agree), so the
# op-count kernels follow them without a list of their own. The files are configure dependencies: a new #define
# re-runs CMake.
function(fcomb_glsl_model_ids out)
  set(ids)
  foreach(file IN LISTS ARGN)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
    file(STRINGS ${file} lines REGEX "^#define FCOMB_(MODEL|BENCH)_[A-Z0-9_]+ +[0-9]+")
    foreach(line IN LISTS lines)
      string(REGEX REPLACE "^#define FCOMB_(MODEL|BENCH)_[A-Z0-9_]+ +([0-9]+).*$" "\\2" id "${line}")
      list(APPEND ids ${id})
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES ids)
  list(SORT ids COMPARE NATURAL)
  set(${out} ${ids} PARENT_SCOPE)
endfunction()
