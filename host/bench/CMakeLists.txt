# fcomb_bench: speed against error — compute throughput, op counts, host coefficient cost.
add_library(fcomb_bench STATIC
  stats.cpp
  kernels.cpp
  throughput.cpp
  opcount.cpp
  host_cost.cpp
  bench_report.cpp
  plan.cpp
  host_cpu.cpp
)
target_include_directories(fcomb_bench PUBLIC ${PROJECT_SOURCE_DIR}/host)
target_link_libraries(fcomb_bench PUBLIC fcomb_models fcomb::vk fcomb_bench_spirv nlohmann_json::nlohmann_json)

# The fragment measurements render scenes, so they need the renderer (glTF, OpenImageIO). An executable links
# exactly one of these two: `fcomb` the real one, `fcomb-core` (no renderer) the one that says it is absent
# (bench/fragment.hpp, fragment_available). Object libraries, so the choice does not depend on link order.
add_library(fcomb_bench_fragment OBJECT fragment.cpp)
target_link_libraries(fcomb_bench_fragment PUBLIC fcomb_bench fcomb_render)
add_library(fcomb_bench_no_fragment OBJECT fragment_unavailable.cpp)
target_link_libraries(fcomb_bench_no_fragment PUBLIC fcomb_bench)
