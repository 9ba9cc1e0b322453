# libFuzzer target for scene loading and conversion. Not part of the normal build: tests/CMakeLists.txt adds this
# folder only with -DFCOMB_BUILD_FUZZERS=ON, which tools/fuzz.sh passes when it configures build-fuzz/ with
# clang-14 and -fsanitize=fuzzer-no-link,address,undefined for every library.
find_package(TinyGLTF CONFIG REQUIRED)
add_executable(fcomb_scene_fuzzer scene_fuzzer.cpp tinygltf_impl.cpp)
target_link_libraries(fcomb_scene_fuzzer PRIVATE fcomb_render TinyGLTF::TinyGLTF)
target_link_options(fcomb_scene_fuzzer PRIVATE -fsanitize=fuzzer)
# tinygltf's own code is not held to the project's warning flags.
set_source_files_properties(tinygltf_impl.cpp PROPERTIES COMPILE_OPTIONS "-w")
