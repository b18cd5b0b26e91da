# Writes OUTPUT: SHARDS ctest entries that together run every test of TEST_EXECUTABLE once,
# each a list of whole suites (--gtest_filter=SuiteA.*:SuiteB.*), with TIMEOUT seconds each.
# A few processes rather than one per suite or test: each start of the test binary costs a
# share of a second. The suites are dealt out by cost, longest first, each to the shard with
# the least so far (the few slow suites below, measured; any other suite counts
# kDefaultTestMs a test), so that no shard is the long pole; each entry's COST is its sum
# in seconds, so that ctest starts the long ones first. Each entry is labelled with the
# suites it runs (`ctest -L Cli` runs those shards).
# Run after each build of the test binary (CMakeLists.txt), as gtest_discover_tests is.
#   cmake -DTEST_EXECUTABLE=... -DOUTPUT=... -DTIMEOUT=... -DWORKING_DIRECTORY=... [-DSHARDS=8] -P discover_test_suites.cmake
if(NOT SHARDS)
  set(SHARDS 8)
endif()
# Suite, milliseconds: the suites that take 0.3 s or more, from `stipple_tests --gtest_brief=0`
# (the sum of their tests' times) on the 2-core VM; remeasure when a suite grows.
set(kSuiteMs
  ToneReproduction 9500  LutLearning 5300  DotCounts/ToneReproduction 4700  ColourSeparation 4400
  PngPlotter 4000  StreamedJob 4000  Sampler 3100  Cli 2900  ExtremeCases 2700  LutRefinement 2400
  FullDisk 2200  CliImportance 2200  Replacing 1900  Signals 1900  ReadFile 1700  NamedPipes 1500
  Numbers 1500  PreviewServerTest 1100  PreviewDraftTone 1100  PngOutput 1000  CompareCommand 700
  StippleJob 600  LoadedLibraries 600  Glyphs 600  PdfOutput 500  Limits 400  CliRoughEdges 300)
set(kDefaultTestMs 15)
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
# Each suite's cost, as "cost|name" padded so that a string sort is a numeric one.
set(costed "")
foreach(i RANGE ${lastSuite})
  string(JSON suite GET "${json}" testsuites ${i} name)
  string(JSON tests LENGTH "${json}" testsuites ${i} testsuite)
  list(FIND kSuiteMs "${suite}" known)
  if(known EQUAL -1)
    math(EXPR cost "${tests} * ${kDefaultTestMs}")
  else()
    math(EXPR index "${known} + 1")
    list(GET kSuiteMs ${index} cost)
  endif()
  string(LENGTH "${cost}" digits)
  while(digits LESS 9)
    string(PREPEND cost "0")
    math(EXPR digits "${digits} + 1")
  endwhile()
  list(APPEND costed "${cost}|${suite}")
endforeach()
list(SORT costed ORDER DESCENDING)
foreach(shard RANGE ${lastShard})
  set(suites_${shard} "")
  set(ms_${shard} 0)
endforeach()
foreach(entry IN LISTS costed)
  string(REPLACE "|" ";" entry "${entry}")
  list(GET entry 0 cost)
  list(GET entry 1 suite)
  string(REGEX REPLACE "^0+([0-9])" "\\1" cost "${cost}")
  set(least 0)
  foreach(shard RANGE ${lastShard})
    if(ms_${shard} LESS ms_${least})
      set(least ${shard})
    endif()
  endforeach()
  list(APPEND suites_${least} "${suite}")
  math(EXPR ms_${least} "${ms_${least}} + ${cost}")
endforeach()
set(script "# Written by cmake/discover_test_suites.cmake from ${TEST_EXECUTABLE}\n")
foreach(shard RANGE ${lastShard})
  math(EXPR number "${shard} + 1")
  set(name "stipple_tests_${number}_of_${SHARDS}")
  list(JOIN suites_${shard} ".*:" filter)
  math(EXPR seconds "(${ms_${shard}} + 999) / 1000")
  string(APPEND script
    "add_test([==[${name}]==] [==[${TEST_EXECUTABLE}]==] [==[--gtest_filter=${filter}.*]==])\n"
    "set_tests_properties([==[${name}]==] PROPERTIES TIMEOUT ${TIMEOUT} WORKING_DIRECTORY [==[${WORKING_DIRECTORY}]==]\n"
    "  COST ${seconds} LABELS [==[${suites_${shard}}]==])\n")
endforeach()
file(WRITE "${OUTPUT}" "${script}")
