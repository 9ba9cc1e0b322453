include(GoogleTest)

add_executable(fcomb_host_tests
  cubic_test.cpp
  models_test.cpp
  sources_test.cpp
  paper_claims_test.cpp
)
target_link_libraries(fcomb_host_tests PRIVATE fcomb_analysis GTest::gtest_main)
gtest_discover_tests(fcomb_host_tests DISCOVERY_TIMEOUT 60)

# The command line: exit codes, one-line errors, well-formed JSON, no half-written files.
add_test(NAME cli_contract COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_contract_test.sh $<TARGET_FILE:fcomb>)

if(FCOMB_WITH_VULKAN)
  add_subdirectory(vk)
endif()
