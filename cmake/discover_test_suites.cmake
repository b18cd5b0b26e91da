# Writes OUTPUT: one ctest entry per GoogleTest suite of TEST_EXECUTABLE, run as
# `TEST_EXECUTABLE --gtest_filter=Suite.*`, with TIMEOUT seconds each. A process per
# suite rather than per test: each start-up costs a process and the dynamic loader.
# Run after each build of the test binary (CMakeLists.txt), as gtest_discover_tests is.
#   cmake -DTEST_EXECUTABLE=... -DOUTPUT=... -DTIMEOUT=... -DWORKING_DIRECTORY=... -P discover_test_suites.cmake
set(listing "${OUTPUT}.json")
execute_process(COMMAND "${TEST_EXECUTABLE}" --gtest_list_tests "--gtest_output=json:${listing}"
  WORKING_DIRECTORY "${WORKING_DIRECTORY}" RESULT_VARIABLE result OUTPUT_QUIET TIMEOUT 60)
if(NOT result EQUAL 0 OR NOT EXISTS "${listing}")
  message(FATAL_ERROR "${TEST_EXECUTABLE} --gtest_list_tests failed (${result})")
endif()
file(READ "${listing}" json)
string(JSON count LENGTH "${json}" testsuites)
set(script "# Written by cmake/discover_test_suites.cmake from ${TEST_EXECUTABLE}\n")
math(EXPR last "${count} - 1")
foreach(i RANGE ${last})
  string(JSON suite GET "${json}" testsuites ${i} name)
  string(APPEND script
    "add_test([==[${suite}]==] [==[${TEST_EXECUTABLE}]==] [==[--gtest_filter=${suite}.*]==])\n"
    "set_tests_properties([==[${suite}]==] PROPERTIES TIMEOUT ${TIMEOUT} WORKING_DIRECTORY [==[${WORKING_DIRECTORY}]==])\n")
endforeach()
file(WRITE "${OUTPUT}" "${script}")
