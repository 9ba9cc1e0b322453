include(GoogleTest)
add_executable(fcomb_model_tests
  models_test.cpp
)
target_link_libraries(fcomb_model_tests PRIVATE fcomb_analysis GTest::gtest_main)
gtest_discover_tests(fcomb_model_tests DISCOVERY_TIMEOUT 60)
