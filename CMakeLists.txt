cmake_minimum_required(VERSION 3.22)
project(stipple VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STIPPLE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STIPPLE_BENCHMARKS "Build the Google Benchmark target" ON)
option(STIPPLE_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang++)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow)
if(STIPPLE_SANITIZE OR STIPPLE_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  # GCC 12 with ASan reports libstdc++'s own std::regex states as maybe uninitialized.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()
if(STIPPLE_SANITIZE)
  # GCC's -fsanitize=undefined leaves out float-to-int overflow (a NaN page size once
  # reached an int in render/plotter_order.cpp); clang's includes it.
  add_compile_options(-fsanitize=float-cast-overflow)
  add_link_options(-fsanitize=float-cast-overflow)
endif()
if(STIPPLE_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(OpenCV REQUIRED COMPONENTS core imgproc photo flann)
find_package(OpenImageIO CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(LCMS2 REQUIRED IMPORTED_TARGET lcms2)  # CIEDE2000 colour differences
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)  # is the glyph style's font installed?
find_package(Threads REQUIRED)
find_package(pugixml REQUIRED)

# The core: tiling, F-codes, sampler, lookup table, point sets, metrics. No I/O libraries.
file(GLOB STIPPLE_CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp)
add_library(stipple_core STATIC ${STIPPLE_CORE_SOURCES})
target_include_directories(stipple_core PUBLIC src)
# The sampler's inner loop gains from -O3's inlining (measured: ~12 % fewer instructions).
target_compile_options(stipple_core PRIVATE $<$<CONFIG:Release>:-O3>)

# The adapters: image input, filters, methods, drawing, command line.
file(GLOB STIPPLE_ADAPTER_SOURCES CONFIGURE_DEPENDS
  src/util/*.cpp src/io/*.cpp src/methods/*.cpp src/render/*.cpp src/pipeline/*.cpp src/cli/*.cpp src/lights/*.cpp src/compare/*.cpp
  filters/*.cpp styles/*.cpp)
list(FILTER STIPPLE_ADAPTER_SOURCES EXCLUDE REGEX "src/cli/main\\.cpp$")
add_library(stipple_adapters STATIC ${STIPPLE_ADAPTER_SOURCES})
target_include_directories(stipple_adapters PUBLIC src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stipple_adapters PUBLIC stipple_core ${OpenCV_LIBS} OpenImageIO::OpenImageIO
  PkgConfig::CAIRO PkgConfig::LCMS2 PkgConfig::FONTCONFIG CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads pugixml::pugixml)
target_include_directories(stipple_adapters SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})

target_compile_definitions(stipple_adapters PRIVATE STIPPLE_VERSION="${PROJECT_VERSION}")

add_executable(stipple src/cli/main.cpp)
target_link_libraries(stipple PRIVATE stipple_adapters)

enable_testing()
find_package(GTest REQUIRED)
find_package(ZLIB REQUIRED)  # the palette PNG test writes its chunks itself
include(GoogleTest)
file(GLOB STIPPLE_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
add_executable(stipple_tests ${STIPPLE_TEST_SOURCES})
target_link_libraries(stipple_tests PRIVATE stipple_adapters GTest::gtest_main GTest::gmock ZLIB::ZLIB)
target_compile_definitions(stipple_tests PRIVATE
  STIPPLE_EXE="$<TARGET_FILE:stipple>" STIPPLE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(stipple_tests stipple)
gtest_discover_tests(stipple_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

if(STIPPLE_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB STIPPLE_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
  add_executable(stipple_bench ${STIPPLE_BENCH_SOURCES})
  target_link_libraries(stipple_bench PRIVATE stipple_adapters benchmark::benchmark)
  target_compile_definitions(stipple_bench PRIVATE STIPPLE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()

if(STIPPLE_FUZZ)
  file(GLOB STIPPLE_FUZZ_SOURCES CONFIGURE_DEPENDS fuzz/*_fuzz.cpp)
  # Only what the targets reach (the core, util, the filters, the image reader): a fuzz
  # build need not compile the whole tool with sanitizers.
  file(GLOB STIPPLE_FUZZ_REACH CONFIGURE_DEPENDS src/util/*.cpp filters/*.cpp src/io/image_input*.cpp)
  add_library(stipple_fuzz_reach STATIC ${STIPPLE_FUZZ_REACH})
  target_include_directories(stipple_fuzz_reach PUBLIC src ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(stipple_fuzz_reach SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(stipple_fuzz_reach PUBLIC stipple_core ${OpenCV_LIBS} OpenImageIO::OpenImageIO Threads::Threads)
  foreach(source ${STIPPLE_FUZZ_SOURCES})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE stipple_fuzz_reach)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
