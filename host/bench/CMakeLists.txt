# fcomb_bench: speed against error — compute throughput, op counts, host coefficient cost.
add_library(fcomb_bench STATIC
  stats.cpp
  kernels.cpp
  throughput.cpp
  opcount.cpp
  host_cost.cpp
  bench_report.cpp
  fragment.cpp
  plan.cpp
)
target_include_directories(fcomb_bench PUBLIC ${PROJECT_SOURCE_DIR}/host)
target_link_libraries(fcomb_bench PUBLIC fcomb_models fcomb::vk fcomb_bench_spirv fcomb_render nlohmann_json::nlohmann_json)

# The `fcomb bench` subcommand lives with the library it drives.
target_sources(fcomb PRIVATE ${PROJECT_SOURCE_DIR}/host/cli/cmd_bench.cpp ${PROJECT_SOURCE_DIR}/host/cli/cmd_report.cpp)
# `fcomb report` runs tools/report.py with the set-up's Python.
set_source_files_properties(${PROJECT_SOURCE_DIR}/host/cli/cmd_report.cpp ${PROJECT_SOURCE_DIR}/host/cli/cmd_bench.cpp
  TARGET_DIRECTORY fcomb PROPERTIES
  COMPILE_DEFINITIONS FCOMB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fcomb PRIVATE fcomb_bench)
