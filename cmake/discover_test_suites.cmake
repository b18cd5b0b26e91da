# Writes OUTPUT: SHARDS ctest entries that together run every test of TEST_EXECUTABLE once,
# each a list of whole suites (--gtest_filter=SuiteA.*:SuiteB.*), with TIMEOUT seconds each.
# A few processes rather than one per suite or test: each start of the test binary costs
# about 0.45 s of CPU (a test run alone against the same test twice in one process); not
# fewer than 8, since the last shard to start is the run's tail (4 shards saved 1.8 s of
# CPU but left one slot idle while the last ran). The suites are dealt out by cost, longest
# first, each to the shard with the least so far (the few slow suites below, measured; any
# other suite counts kDefaultTestMs a test), so that no shard is the long pole; each
# entry's COST is its sum in seconds, so that ctest starts the long ones first. Each entry
# is labelled with the suites it runs (`ctest -L Cli` runs those shards).
# Run after each build of the test binary (CMakeLists.txt), as gtest_discover_tests is.
#   cmake -DTEST_EXECUTABLE=... -DOUTPUT=... -DTIMEOUT=... -DWORKING_DIRECTORY=... [-DSHARDS=8] -P discover_test_suites.cmake
if(NOT SHARDS)
  set(SHARDS 8)
endif()
# Suite, milliseconds of CPU: the suites that take 0.25 s or more on the 2-core VM, from
# two ctest runs' logs (each suite's "ms total" line, the mean of the two, scaled by 0.19,
# the median ratio of the earlier table's figures to these: at load 5-9 wall time is
# inflated about fivefold); StreamedJob, StreamedColour, StreamedStyles and StreamedFilters from a run of each alone
# (user + system, less the 0.45 s start). December 2026; remeasure when a suite grows: a
# suite missing here counts kDefaultTestMs a test, and StreamedFilters (added without a
# figure) made one shard 82 s of a 236 s run, started last for its small COST.
# ColourSeparation (128 x 128 patches) and Numbers (in-process) rescaled by their own
# before/after ratio, run alone at load 4. ImageBands from three runs alone (2.4-3.1 s, load 3-4).
set(kSuiteMs
  StreamedJob 13000  StreamedColour 11300  StreamedStyles 10700  StreamedFilters 7600  ToneReproduction 5400  DotCounts/ToneReproduction 3900
  ColourSeparation 1100  LutLearning 3600  PngPlotter 3500  StreamedPdf 3300  Signals 2800  Sampler 2800
  LutRefinement 2300  ExtremeCases 2100  MemoryFailure 1800  Cli 1800  StippleJob 1800  MarkPieces 1600
  CliImportance 1500  FullDisk 1500  PreviewDraftPng 1500  LoadedLibraries 1400  Replacing 1300  PngOutput 1300
  TileEdgeLines 1000  CompareCommand 800  NamedPipes 700  SvgOutput 600  PlotterOrder 400
  PdfOutput 400  PreviewServerTest 400  CliRoughEdges 400  CorrectionTable 400  PixelLloyd 400
  EveryStyle/StyleTone 400  Glyphs 400  ReadFile 300  CompareMethods 300  ImageBands 2000)
set(kDefaultTestMs 15)
# Follower, leader: suites that share a fixture built once per process
# (tests/drawing_fixtures.hpp) go to the leader's shard, their costs summed.
set(kSuitesTogether PngPlotter ToneReproduction)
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
  set(cost_${suite} ${cost})
endforeach()
# The followers' costs joined to their leaders' (a leader not in the binary leaves the follower alone).
set(names_together "")
list(LENGTH kSuitesTogether pairs)
math(EXPR lastPair "${pairs} / 2 - 1")
foreach(p RANGE ${lastPair})
  math(EXPR f "${p} * 2")
  math(EXPR l "${p} * 2 + 1")
  list(GET kSuitesTogether ${f} follower)
  list(GET kSuitesTogether ${l} leader)
  if(DEFINED cost_${follower} AND DEFINED cost_${leader})
    math(EXPR cost_${leader} "${cost_${leader}} + ${cost_${follower}}")
    string(APPEND joined_${leader} ",${follower}")
    list(APPEND names_together ${follower})
  endif()
endforeach()
foreach(i RANGE ${lastSuite})
  string(JSON suite GET "${json}" testsuites ${i} name)
  list(FIND names_together "${suite}" follows)
  if(NOT follows EQUAL -1)
    continue()
  endif()
  set(cost ${cost_${suite}})
  string(LENGTH "${cost}" digits)
  while(digits LESS 9)
    string(PREPEND cost "0")
    math(EXPR digits "${digits} + 1")
  endwhile()
  list(APPEND costed "${cost}|${suite}${joined_${suite}}")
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
  string(REPLACE "," ";" suite "${suite}")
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
