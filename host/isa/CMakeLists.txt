# fcomb_isa: every benchmark kernel and renderer fragment pipeline created on a device without allocating memory or
# submitting work, so a driver that can compile but not run (RADV on null hardware) shows its code for each
# (`fcomb isa`, tools/radv_isa.py, docs/gpu-isa.md). No image, glTF or window library: it goes into fcomb-core.
add_library(fcomb_isa STATIC compile_only.cpp)
target_include_directories(fcomb_isa PUBLIC ${PROJECT_SOURCE_DIR}/host)
target_link_libraries(fcomb_isa PUBLIC fcomb_bench fcomb_models fcomb::vk fcomb_bench_spirv fcomb_embedded_spirv)
