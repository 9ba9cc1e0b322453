# A smoke run of the benchmark (no timing asserted).
add_executable(fcomb_bench_tests bench_smoke_test.cpp)
target_link_libraries(fcomb_bench_tests PRIVATE fcomb_bench GTest::gtest_main)
fcomb_discover_vulkan_tests(fcomb_bench_tests PREFIX "bench." TIMEOUT 300)
target_include_directories(fcomb_bench_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
