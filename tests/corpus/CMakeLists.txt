# Reliability (issue 7): the malformed-scene corpus through `fcomb render`, bad numbers on every subcommand, and
# render + conform repeated 50 times in one process (no leaked memory or Vulkan objects).
# Under AddressSanitizer (the asan preset) `ulimit -v` cannot be used: ASan reserves terabytes of shadow address
# space. There an out-of-memory or oversized allocation is an ASan abort, which the exit-code checks catch.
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

# What the texture pixel budget costs in resident memory, the figure docs/rendering.md states (issue 25); two small
# renders. ulimit-free: it measures peak RSS with wait4. Not under ASan (its allocator's own reservations).
if(NOT CMAKE_CXX_FLAGS MATCHES "fsanitize=[^ ]*address")
  add_test(NAME texture_memory COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/texture_memory_test.py $<TARGET_FILE:fcomb>)
  set_tests_properties(texture_memory PROPERTIES ENVIRONMENT "${FCOMB_VK_TEST_ENV}" LABELS "vulkan;reliability"
                                      SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

add_executable(fcomb_repeat_tests repeat_test.cpp)
target_link_libraries(fcomb_repeat_tests PRIVATE fcomb_render fcomb_conform fcomb_render_test_scenes GTest::gtest_main)
target_include_directories(fcomb_repeat_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/render)
# Two explicit tests rather than gtest_discover_tests: CMake 3.25's discovery flattens list-valued PROPERTIES, so
# ENVIRONMENT "${FCOMB_VK_TEST_ENV}" would keep only its first entry and LABELS would be mangled.
foreach(_case RenderAndConform50TimesOnOneDevice WholeSession50Times)
  add_test(NAME repeat.Repeat.${_case} COMMAND fcomb_repeat_tests --gtest_filter=Repeat.${_case})
  set_tests_properties(repeat.Repeat.${_case} PROPERTIES ENVIRONMENT "${FCOMB_VK_TEST_ENV}"
                       LABELS "vulkan;reliability" TIMEOUT 900)
endforeach()

# The asan test preset preloads this (LD_PRELOAD) so driver modules stay loaded for LeakSanitizer's symbolizer.
if(_fcomb_vm_flag)
  add_library(fcomb_asan_keep_modules SHARED keep_modules.cpp)
  target_compile_options(fcomb_asan_keep_modules PRIVATE -fno-sanitize=all)
  target_link_options(fcomb_asan_keep_modules PRIVATE -fno-sanitize=all)
endif()

# The Khronos glTF-Validator as an oracle (issue 13): every file it reports an error for is refused or accepted by a
# lenient rule the README lists, every file it passes renders or is refused by a listed limit. Skipped (77) without
# node or the package tools/setup.sh installs into .cache/gltf-validator; the classifier's own test needs neither.
add_test(NAME validator_oracle
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/validator_oracle.py $<TARGET_FILE:fcomb>
                 ${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.py $<TARGET_FILE:fcomb_make_test_scenes>
                 ${PROJECT_SOURCE_DIR}/assets ${PROJECT_SOURCE_DIR}/README.md
                 ${PROJECT_SOURCE_DIR}/.cache/gltf-validator/node_modules/gltf-validator
                 --extra ${PROJECT_SOURCE_DIR}/../shared/scenes/Cube/Cube.gltf)
set_tests_properties(validator_oracle PROPERTIES ENVIRONMENT "${FCOMB_VK_TEST_ENV}" LABELS "vulkan;reliability"
                     SKIP_RETURN_CODE 77 TIMEOUT 900)
add_test(NAME validator_oracle_classifier COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/validator_oracle.py --self-test)
set_tests_properties(validator_oracle_classifier PROPERTIES LABELS reliability)
