# fcomb_discover_vulkan_tests(<target> PREFIX <p> TIMEOUT <s>)
#
# gtest_discover_tests for suites that need the lavapipe pin (FCOMB_VK_TEST_ENV). CMake 3.25's discovery writes
# each PROPERTIES element as its own argument, so a list-valued ENVIRONMENT keeps only its first entry (and the
# rest are misread as property names, which silently dropped LABELS and TIMEOUT). The environment therefore goes
# in through the target's CROSSCOMPILING_EMULATOR, which discovery puts in front of both the listing run and every
# test command: `cmake -E env VAR=... <test>`. Only scalar properties remain.
include(GoogleTest)

function(fcomb_discover_vulkan_tests target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "PREFIX;TIMEOUT" "")
  if(NOT arg_PREFIX OR NOT arg_TIMEOUT)
    message(FATAL_ERROR "fcomb_discover_vulkan_tests(${target}): PREFIX and TIMEOUT are required")
  endif()
  set_target_properties(${target} PROPERTIES
    CROSSCOMPILING_EMULATOR "${CMAKE_COMMAND};-E;env;${FCOMB_VK_TEST_ENV}")
  gtest_discover_tests(${target}
    TEST_PREFIX "${arg_PREFIX}"
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS vulkan TIMEOUT ${arg_TIMEOUT}
  )
endfunction()
