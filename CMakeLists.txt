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

# Only the libraries a target calls are recorded as needed (start-up pays for each one).
add_link_options(LINKER:--as-needed)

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
  src/util/*.cpp src/params/*.cpp src/io/*.cpp src/methods/*.cpp src/render/*.cpp src/pipeline/*.cpp src/cli/*.cpp src/lights/*.cpp src/compare/*.cpp
  filters/*.cpp styles/*.cpp)
list(FILTER STIPPLE_ADAPTER_SOURCES EXCLUDE REGEX "src/cli/main\\.cpp$")
# The code that calls OpenImageIO, whose Debian build loads ~200 shared libraries
# (io/image_codec.hpp): not in the adapters, but in the module the binary opens on first use.
set(STIPPLE_OIIO_SOURCES src/io/image_input.cpp src/io/image_input_exr_guard.cpp src/io/oiio_codec.cpp)
list(FILTER STIPPLE_ADAPTER_SOURCES EXCLUDE REGEX "src/io/(image_input|image_input_exr_guard|oiio_codec)\\.cpp$")
add_library(stipple_adapters STATIC ${STIPPLE_ADAPTER_SOURCES})
target_include_directories(stipple_adapters PUBLIC src ${CMAKE_CURRENT_SOURCE_DIR})
# OpenImageIO's headers only (its bundled fmt is header-only); its libraries are the module's.
target_link_libraries(stipple_adapters PUBLIC stipple_core ${OpenCV_LIBS} ${CMAKE_DL_LIBS}
  PkgConfig::CAIRO PkgConfig::LCMS2 PkgConfig::FONTCONFIG CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads pugixml::pugixml)
target_include_directories(stipple_adapters SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS}
  $<TARGET_PROPERTY:OpenImageIO::OpenImageIO,INTERFACE_INCLUDE_DIRECTORIES>)

target_compile_definitions(stipple_adapters PRIVATE STIPPLE_VERSION="${PROJECT_VERSION}")
include(GNUInstallDirs)
set(STIPPLE_MODULE_DIR ${CMAKE_INSTALL_FULL_LIBDIR}/stipple)
file(RELATIVE_PATH STIPPLE_MODULE_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR} ${STIPPLE_MODULE_DIR})
set_property(SOURCE src/io/image_codec.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  STIPPLE_MODULE_DIR="${STIPPLE_MODULE_DIR}" STIPPLE_MODULE_FROM_BIN="${STIPPLE_MODULE_FROM_BIN}")

# The OpenImageIO code as objects: built into the module, and linked directly into the
# tests, benchmarks and fuzz targets (which then use it without the module).
add_library(stipple_oiio_objects OBJECT ${STIPPLE_OIIO_SOURCES})
set_target_properties(stipple_oiio_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(stipple_oiio_objects PUBLIC src)
target_include_directories(stipple_oiio_objects SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(stipple_oiio_objects PUBLIC OpenImageIO::OpenImageIO opencv_core)

# stipple_oiio.so, beside the binary (and installed in STIPPLE_MODULE_DIR). It carries its
# own copy of the few helpers the reader shares with the binary.
add_library(stipple_oiio MODULE src/io/linear_light.cpp src/util/error.cpp src/util/memory_file.cpp src/util/read_file.cpp)
target_link_libraries(stipple_oiio PRIVATE stipple_oiio_objects)
if(NOT STIPPLE_SANITIZE AND NOT STIPPLE_FUZZ)  # clang's static sanitizer runtime is the binary's
  target_link_options(stipple_oiio PRIVATE LINKER:--no-undefined)
endif()
set_target_properties(stipple_oiio PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_executable(stipple src/cli/main.cpp)
target_link_libraries(stipple PRIVATE stipple_adapters)
add_dependencies(stipple stipple_oiio)
install(TARGETS stipple RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS stipple_oiio LIBRARY DESTINATION ${STIPPLE_MODULE_DIR})

# The Python module (python/, docs/python.md): on where Debian's pybind11-dev is installed
# (not in sanitized builds: a plain python3 cannot load an ASan extension).
# Its extension links the static libraries, so they are position-independent.
find_path(STIPPLE_PYBIND11_INCLUDE pybind11/pybind11.h)
set(STIPPLE_PYTHON_DEFAULT OFF)
if(STIPPLE_PYBIND11_INCLUDE AND NOT STIPPLE_SANITIZE AND NOT STIPPLE_FUZZ)
  set(STIPPLE_PYTHON_DEFAULT ON)
endif()
option(STIPPLE_PYTHON "Build the Python module 'stipple' (needs pybind11-dev)" ${STIPPLE_PYTHON_DEFAULT})
set_target_properties(stipple_core stipple_adapters PROPERTIES POSITION_INDEPENDENT_CODE ON)

enable_testing()
find_package(GTest REQUIRED)
find_package(ZLIB REQUIRED)  # the palette PNG test writes its chunks itself
file(GLOB STIPPLE_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
add_executable(stipple_tests ${STIPPLE_TEST_SOURCES})
target_link_libraries(stipple_tests PRIVATE stipple_oiio_objects stipple_adapters GTest::gtest_main GTest::gmock ZLIB::ZLIB)
target_compile_definitions(stipple_tests PRIVATE
  STIPPLE_EXE="$<TARGET_FILE:stipple>" STIPPLE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  STIPPLE_MODULE_DIR="${STIPPLE_MODULE_DIR}")
add_dependencies(stipple_tests stipple)
# One ctest entry per suite (`--gtest_filter=Suite.*`), listed after each build of the
# test binary: a process per test paid ~380 start-ups.
set(STIPPLE_SUITES_FILE ${CMAKE_CURRENT_BINARY_DIR}/stipple_tests_suites.cmake)
add_custom_command(TARGET stipple_tests POST_BUILD
  COMMAND ${CMAKE_COMMAND} -DTEST_EXECUTABLE=$<TARGET_FILE:stipple_tests> -DOUTPUT=${STIPPLE_SUITES_FILE}
    -DTIMEOUT=600 -DWORKING_DIRECTORY=${CMAKE_CURRENT_BINARY_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/discover_test_suites.cmake
  BYPRODUCTS ${STIPPLE_SUITES_FILE}
  VERBATIM)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/stipple_tests_include.cmake
  "if(EXISTS [==[${STIPPLE_SUITES_FILE}]==])\n  include([==[${STIPPLE_SUITES_FILE}]==])\n"
  "else()\n  add_test(stipple_tests_NOT_BUILT stipple_tests_NOT_BUILT)\nendif()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/stipple_tests_include.cmake)

if(STIPPLE_PYTHON)
  add_subdirectory(python)
endif()

if(STIPPLE_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB STIPPLE_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
  add_executable(stipple_bench ${STIPPLE_BENCH_SOURCES})
  target_link_libraries(stipple_bench PRIVATE stipple_oiio_objects stipple_adapters benchmark::benchmark)
  target_compile_definitions(stipple_bench PRIVATE
    STIPPLE_EXE="$<TARGET_FILE:stipple>" STIPPLE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(stipple_bench stipple)
endif()

if(STIPPLE_FUZZ)
  file(GLOB STIPPLE_FUZZ_SOURCES CONFIGURE_DEPENDS fuzz/*_fuzz.cpp)
  # Only what the targets reach (the core, util, the filters, the image reader): a fuzz
  # build need not compile the whole tool with sanitizers.
  # The reader comes as stipple_oiio_objects: an object library, so that oiio_codec.cpp's
  # stipple_oiio_codec, only weakly referenced, is linked in (from an archive it was not,
  # and every input failed to find the image module).
  file(GLOB STIPPLE_FUZZ_REACH CONFIGURE_DEPENDS src/util/*.cpp src/params/param.cpp filters/*.cpp
  src/io/image_codec.cpp src/io/linear_light.cpp)
  add_library(stipple_fuzz_reach STATIC ${STIPPLE_FUZZ_REACH})
  target_include_directories(stipple_fuzz_reach PUBLIC src ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(stipple_fuzz_reach SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(stipple_fuzz_reach PUBLIC stipple_core ${OpenCV_LIBS} OpenImageIO::OpenImageIO Threads::Threads)
  foreach(source ${STIPPLE_FUZZ_SOURCES})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE stipple_oiio_objects stipple_fuzz_reach)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
