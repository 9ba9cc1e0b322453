# Reliability (issue 7): the malformed-scene corpus through `fcomb render`, bad numbers on every subcommand, and
# render + conform repeated 50 times in one process (no leaked memory or Vulkan objects).
include(GoogleTest)

# Under AddressSanitizer (the asan preset) `ulimit -v` cannot be used: ASan reserves terabytes of shadow address
# space. ASan's allocator then bounds memory instead (allocator_may_return_null=0: a huge allocation aborts).
set(_fcomb_vm_flag "")
if(CMAKE_CXX_FLAGS MATCHES "fsanitize=[^ ]*address")
  set(_fcomb_vm_flag --no-vm-limit)
endif()

add_test(NAME corpus COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corpus_test.sh $<TARGET_FILE:fcomb>
                             ${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.py --validation ${_fcomb_vm_flag})
set_tests_properties(corpus PROPERTIES ENVIRONMENT "${FCOMB_VK_TEST_ENV}" LABELS "vulkan;reliability" TIMEOUT 900)

add_test(NAME cli_numbers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_numbers_test.sh $<TARGET_FILE:fcomb>
                                  ${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.py ${_fcomb_vm_flag})
set_tests_properties(cli_numbers PROPERTIES ENVIRONMENT "${FCOMB_VK_TEST_ENV}" LABELS "vulkan;reliability" TIMEOUT 900)

add_executable(fcomb_repeat_tests repeat_test.cpp)
target_link_libraries(fcomb_repeat_tests PRIVATE fcomb_render fcomb_conform fcomb_render_test_scenes GTest::gtest_main)
target_include_directories(fcomb_repeat_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/render)
gtest_discover_tests(fcomb_repeat_tests
  TEST_PREFIX "repeat."
  DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "${FCOMB_VK_TEST_ENV}" LABELS "vulkan;reliability" TIMEOUT 900
)

# The asan test preset preloads this (LD_PRELOAD) so driver modules stay loaded for LeakSanitizer's symbolizer.
if(_fcomb_vm_flag)
  add_library(fcomb_asan_keep_modules SHARED keep_modules.cpp)
  target_compile_options(fcomb_asan_keep_modules PRIVATE -fno-sanitize=all)
  target_link_options(fcomb_asan_keep_modules PRIVATE -fno-sanitize=all)
endif()
