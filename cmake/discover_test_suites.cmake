# Writes OUTPUT: SHARDS ctest entries that together run every test of TEST_EXECUTABLE once,
# as GoogleTest's sharding splits them (GTEST_TOTAL_SHARDS, GTEST_SHARD_INDEX: test k of
# the list goes to shard k mod SHARDS), with TIMEOUT seconds each. A few processes rather
# than one per suite or test: each start of the test binary costs 0.6 s of loading
# OpenImageIO's closure, and the round-robin spreads the long suites over the shards.
# Each entry is labelled with the suites it runs (`ctest -L Cli` runs those shards).
# Run after each build of the test binary (CMakeLists.txt), as gtest_discover_tests is.
#   cmake -DTEST_EXECUTABLE=... -DOUTPUT=... -DTIMEOUT=... -DWORKING_DIRECTORY=... [-DSHARDS=8] -P discover_test_suites.cmake
if(NOT SHARDS)
  set(SHARDS 8)
endif()
set(listing "${OUTPUT}.json")
execute_process(COMMAND "${TEST_EXECUTABLE}" --gtest_list_tests "--gtest_output=json:${listing}"
  WORKING_DIRECTORY "${WORKING_DIRECTORY}" RESULT_VARIABLE result OUTPUT_QUIET TIMEOUT 60)
if(NOT result EQUAL 0 OR NOT EXISTS "${listing}")
  message(FATAL_ERROR "${TEST_EXECUTABLE} --gtest_list_tests failed (${result})")
endif()
file(READ "${listing}" json)
string(JSON suites LENGTH "${json}" testsuites)
math(EXPR lastSuite "${suites} - 1")
math(EXPR lastShard "${SHARDS} - 1")
foreach(shard RANGE ${lastShard})
  set(labels_${shard} "")
endforeach()
# The suites of each shard, by the same rule GoogleTest uses (position in the whole list).
set(position 0)
foreach(i RANGE ${lastSuite})
  string(JSON suite GET "${json}" testsuites ${i} name)
  string(JSON tests LENGTH "${json}" testsuites ${i} testsuite)
  foreach(t RANGE 1 ${tests})
    math(EXPR shard "${position} % ${SHARDS}")
    list(FIND labels_${shard} "${suite}" known)
    if(known EQUAL -1)
      list(APPEND labels_${shard} "${suite}")
    endif()
    math(EXPR position "${position} + 1")
  endforeach()
endforeach()
set(script "# Written by cmake/discover_test_suites.cmake from ${TEST_EXECUTABLE}\n")
foreach(shard RANGE ${lastShard})
  math(EXPR number "${shard} + 1")
  set(name "stipple_tests_${number}_of_${SHARDS}")
  string(APPEND script
    "add_test([==[${name}]==] [==[${TEST_EXECUTABLE}]==])\n"
    "set_tests_properties([==[${name}]==] PROPERTIES TIMEOUT ${TIMEOUT} WORKING_DIRECTORY [==[${WORKING_DIRECTORY}]==]\n"
    "  ENVIRONMENT [==[GTEST_TOTAL_SHARDS=${SHARDS};GTEST_SHARD_INDEX=${shard}]==] LABELS [==[${labels_${shard}}]==])\n")
endforeach()
file(WRITE "${OUTPUT}" "${script}")
