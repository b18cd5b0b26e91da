cmake_minimum_required(VERSION 3.22)
project(stipple VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STIPPLE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STIPPLE_BUILD_TESTS "Build the tests (stipple_tests, the layering and install checks)" ON)
option(STIPPLE_BUILD_BENCHMARKS "Build the Google Benchmark target" ON)
if(DEFINED STIPPLE_BENCHMARKS)  # its former name
  set(STIPPLE_BUILD_BENCHMARKS ${STIPPLE_BENCHMARKS})
endif()
option(STIPPLE_WERROR "Make compiler warnings errors (CI)" OFF)
option(STIPPLE_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang++)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow)
if(STIPPLE_WERROR)
  add_compile_options(-Werror)
endif()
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
pkg_check_modules(HTTPLIB REQUIRED cpp-httplib)  # stipple preview's server (src/cli/preview_server.cpp)
find_package(PNG REQUIRED)   # PNG and JPEG read without the OpenImageIO module (io/direct_readers.hpp)
find_package(JPEG REQUIRED)

include(GNUInstallDirs)
include(cmake/stipple_layers.cmake)
set(STIPPLE_OIIO_INCLUDES $<TARGET_PROPERTY:OpenImageIO::OpenImageIO,INTERFACE_INCLUDE_DIRECTORIES>)

# The layers, lowest first (docs: cmake/stipple_layers.cmake; checked by ctest's layering test).
# The core: tiling, F-codes, sampler, lookup table, point sets, metrics. The standard library only.
stipple_layer(core FOLDER src/core STANDARD_ONLY LIBS_PRIVATE Threads::Threads)
# The sampler's inner loop gains from -O3's inlining (measured: ~12 % fewer instructions).
target_compile_options(stipple_core PRIVATE $<$<CONFIG:Release>:-O3>)
stipple_layer(util FOLDER src/util PUBLIC core)
# The data passed between the stages: the importance map, the points, the marks, the drawing.
# Plain buffers: the standard library and the core only (the layering test holds it to that).
stipple_layer(model FOLDER src/model HEADER_ONLY STANDARD_ONLY PUBLIC core)
# The adapters' OpenCV views of the model's buffers (a cv::Mat header on a map, a map adopting one).
stipple_layer(model_cv FOLDER src/model_cv HEADER_ONLY PUBLIC model LIBS_PUBLIC opencv_core)
# The parameter model: every option, filter, style, lut and compare parameter declared once.
stipple_layer(params FOLDER src/params PUBLIC util LIBS_PUBLIC CLI11::CLI11 LIBS_PRIVATE nlohmann_json::nlohmann_json)
stipple_layer(filters FOLDER filters PUBLIC core params PRIVATE util LIBS_PUBLIC opencv_core LIBS_PRIVATE opencv_imgproc opencv_photo)
# The code that calls OpenImageIO, whose Debian build loads ~200 shared libraries
# (io/image_codec.hpp): not in stipple_io, but in the module the binary opens on first use.
stipple_layer(io FOLDER src/io PUBLIC model util
  LIBS_PUBLIC opencv_core LIBS_PRIVATE opencv_imgproc ${CMAKE_DL_LIBS} PNG::PNG JPEG::JPEG
  EXCLUDE "src/io/(image_input|image_input_exr_guard|oiio_codec)\\.cpp$")
# OpenImageIO's headers only, for the version it was built against.
target_include_directories(stipple_io SYSTEM PRIVATE ${STIPPLE_OIIO_INCLUDES})
stipple_layer(render FOLDER src/render PUBLIC model util PRIVATE core
  LIBS_PUBLIC opencv_core LIBS_PRIVATE PkgConfig::CAIRO opencv_imgproc)
stipple_layer(styles FOLDER styles PUBLIC model params PRIVATE util core model_cv
  LIBS_PRIVATE opencv_imgproc PkgConfig::CAIRO PkgConfig::FONTCONFIG pugixml::pugixml)
stipple_layer(methods FOLDER src/methods PUBLIC core params PRIVATE util
  LIBS_PUBLIC opencv_core LIBS_PRIVATE opencv_imgproc opencv_flann nlohmann_json::nlohmann_json Threads::Threads)
stipple_layer(pipeline FOLDER src/pipeline PUBLIC core model io render styles PRIVATE util filters model_cv
  LIBS_PUBLIC opencv_core LIBS_PRIVATE opencv_imgproc Threads::Threads)
target_include_directories(stipple_pipeline SYSTEM PRIVATE ${STIPPLE_OIIO_INCLUDES})  # fmt, header-only
# The paper's section 5: an environment map to point lights, through the sample stage.
stipple_layer(lights FOLDER src/lights PUBLIC core model pipeline PRIVATE model_cv LIBS_PUBLIC opencv_core LIBS_PRIVATE opencv_imgproc)
stipple_layer(compare FOLDER src/compare PUBLIC core model params methods pipeline io render PRIVATE util styles model_cv
  LIBS_PUBLIC opencv_core LIBS_PRIVATE opencv_imgproc PkgConfig::CAIRO PkgConfig::LCMS2 nlohmann_json::nlohmann_json
  Threads::Threads)
stipple_layer(cli FOLDER src/cli PRIVATE core util params model filters io render styles methods lights pipeline compare
  LIBS_PRIVATE opencv_core PkgConfig::CAIRO CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads
  EXCLUDE "src/cli/main\\.cpp$")
target_compile_definitions(stipple_cli PRIVATE STIPPLE_VERSION="${PROJECT_VERSION}")
# cpp-httplib's flags (its build's OpenSSL, zlib, brotli support) only where its header is read.
target_link_libraries(stipple_cli PRIVATE ${HTTPLIB_LINK_LIBRARIES})
set_source_files_properties(src/cli/preview_server.cpp tests/preview_server_test.cpp bench/preview_bench.cpp
  PROPERTIES COMPILE_OPTIONS "${HTTPLIB_CFLAGS_OTHER}")
# The preview's page, embedded in the binary (no file is served from the disk).
file(READ src/cli/preview_page.html STIPPLE_PREVIEW_PAGE)
configure_file(cmake/preview_page.inc.in ${CMAKE_CURRENT_BINARY_DIR}/generated/preview_page.inc @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS src/cli/preview_page.html)
set_source_files_properties(src/cli/preview_server.cpp PROPERTIES
  INCLUDE_DIRECTORIES ${CMAKE_CURRENT_BINARY_DIR}/generated)
stipple_write_layer_table()

# Everything but the OpenImageIO code, for the tests, the benchmarks and the Python module.
add_library(stipple_adapters INTERFACE)
target_link_libraries(stipple_adapters INTERFACE stipple_cli stipple_compare stipple_pipeline stipple_lights
  stipple_methods stipple_styles stipple_render stipple_io stipple_filters stipple_params stipple_model_cv stipple_model stipple_util stipple_core
  ${OpenCV_LIBS} ${CMAKE_DL_LIBS} PkgConfig::CAIRO PkgConfig::LCMS2 PkgConfig::FONTCONFIG CLI11::CLI11
  nlohmann_json::nlohmann_json Threads::Threads pugixml::pugixml PNG::PNG JPEG::JPEG)
target_include_directories(stipple_adapters SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS} ${STIPPLE_OIIO_INCLUDES})
foreach(layer core util params filters io render styles methods lights pipeline compare cli)
  target_include_directories(stipple_${layer} SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
endforeach()

set(STIPPLE_MODULE_DIR ${CMAKE_INSTALL_FULL_LIBDIR}/stipple)
file(RELATIVE_PATH STIPPLE_MODULE_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR} ${STIPPLE_MODULE_DIR})
set_property(SOURCE src/io/image_codec.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  STIPPLE_MODULE_DIR="${STIPPLE_MODULE_DIR}" STIPPLE_MODULE_FROM_BIN="${STIPPLE_MODULE_FROM_BIN}")

# The OpenImageIO code as objects: built into the module, and linked directly into the
# tests, benchmarks and fuzz targets (which then use it without the module).
set(STIPPLE_OIIO_SOURCES src/io/image_input.cpp src/io/image_input_exr_guard.cpp src/io/oiio_codec.cpp)
add_library(stipple_oiio_objects OBJECT ${STIPPLE_OIIO_SOURCES})
set_target_properties(stipple_oiio_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(stipple_oiio_objects PUBLIC src)
target_include_directories(stipple_oiio_objects SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(stipple_oiio_objects PUBLIC OpenImageIO::OpenImageIO opencv_core)

# stipple_oiio.so, beside the binary (and installed in STIPPLE_MODULE_DIR). It carries its
# own copy of the few helpers the reader shares with the binary.
add_library(stipple_oiio MODULE src/io/linear_light.cpp src/io/sample_decoding.cpp src/util/error.cpp
  src/util/memory_file.cpp src/util/pixel_limit.cpp src/util/read_file.cpp src/util/srgb.cpp)
target_link_libraries(stipple_oiio PRIVATE stipple_oiio_objects)
if(NOT STIPPLE_SANITIZE AND NOT STIPPLE_FUZZ)  # clang's static sanitizer runtime is the binary's
  target_link_options(stipple_oiio PRIVATE LINKER:--no-undefined)
endif()
set_target_properties(stipple_oiio PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_executable(stipple src/cli/main.cpp)
target_link_libraries(stipple PRIVATE stipple_cli stipple_util)
add_dependencies(stipple stipple_oiio)

# cmake --install: the binary, its image module where the binary looks for it
# (bin/../lib/stipple, io/image_codec.cpp), and the core library for other projects:
# its headers, find_package(stipple) giving stipple::core, and stipple.pc.
install(TARGETS stipple RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS stipple_oiio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/stipple)
set_target_properties(stipple_core PROPERTIES EXPORT_NAME core)
target_include_directories(stipple_core INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/stipple>)
install(TARGETS stipple_core EXPORT stippleTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY src/core/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/stipple/core FILES_MATCHING PATTERN "*.hpp")
install(EXPORT stippleTargets NAMESPACE stipple:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/stipple)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/stippleConfig.cmake.in ${CMAKE_BINARY_DIR}/stippleConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/stipple)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/stippleConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/stippleConfig.cmake ${CMAKE_BINARY_DIR}/stippleConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/stipple)
# The .pc file names the prefix: written at install time, so that --prefix moves it along.
install(CODE "set(CMAKE_INSTALL_PREFIX \"\${CMAKE_INSTALL_PREFIX}\")
  set(CMAKE_INSTALL_LIBDIR \"${CMAKE_INSTALL_LIBDIR}\")
  set(CMAKE_INSTALL_INCLUDEDIR \"${CMAKE_INSTALL_INCLUDEDIR}\")
  set(PROJECT_VERSION \"${PROJECT_VERSION}\")
  configure_file(\"${CMAKE_CURRENT_SOURCE_DIR}/cmake/stipple.pc.in\"
    \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig/stipple.pc\" @ONLY)")

# The Python module (python/, docs/python.md): on where Debian's pybind11-dev is installed
# (not in sanitized builds: a plain python3 cannot load an ASan extension).
# Its extension links the static libraries, so they are position-independent.
find_path(STIPPLE_PYBIND11_INCLUDE pybind11/pybind11.h)
set(STIPPLE_PYTHON_DEFAULT OFF)
if(STIPPLE_PYBIND11_INCLUDE AND NOT STIPPLE_SANITIZE AND NOT STIPPLE_FUZZ)
  set(STIPPLE_PYTHON_DEFAULT ON)
endif()
option(STIPPLE_PYTHON "Build the Python module 'stipple' (needs pybind11-dev)" ${STIPPLE_PYTHON_DEFAULT})

if(STIPPLE_BUILD_TESTS)
enable_testing()
find_package(GTest REQUIRED)
find_package(ZLIB REQUIRED)  # the palette PNG test writes its chunks itself
file(GLOB STIPPLE_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
add_executable(stipple_tests ${STIPPLE_TEST_SOURCES})
target_link_libraries(stipple_tests PRIVATE stipple_oiio_objects stipple_adapters GTest::gtest_main GTest::gmock ZLIB::ZLIB
  PNG::PNG JPEG::JPEG)  # the direct readers' tests write their files with libpng and libjpeg
target_compile_definitions(stipple_tests PRIVATE
  STIPPLE_EXE="$<TARGET_FILE:stipple>" STIPPLE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  STIPPLE_MODULE_DIR="${STIPPLE_MODULE_DIR}")
add_dependencies(stipple_tests stipple)
# The streamed benchmark's 1.2-gigapixel image, by the tests' own writer (scripts/bench-streamed.sh).
add_executable(stipple_write_large_tiff tests/tools/write_large_tiff.cpp)
target_link_libraries(stipple_write_large_tiff PRIVATE OpenImageIO::OpenImageIO)
add_dependencies(stipple_tests stipple_write_large_tiff)
# A few ctest entries, each a GoogleTest shard of the test binary (cmake/discover_test_suites.cmake),
# listed after each build of it: a process per suite paid 90 start-ups of 0.6 s.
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
# docs/cluster.md's recipes run by GNU parallel on localhost (tests/cluster_recipes_test.sh).
add_test(NAME cluster_recipes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cluster_recipes_test.sh
  $<TARGET_FILE:stipple> ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cluster_recipes PROPERTIES COST 30)  # seconds: ctest -j starts the long entries first

# `stipple preview` in a real browser (Debian's chromium, chromium-driver, python3-selenium,
# hence Debian's python3): exit 77, a skip, when they are missing. Screenshots go to
# $STIPPLE_SCREENSHOTS when set; docs/preview.md's latency figures come from a longer run
# (scripts/bench-preview.sh), which also times 200 000 points (about 10 s of a loaded run here).
find_program(STIPPLE_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(STIPPLE_SYSTEM_PYTHON)
  add_test(NAME preview_browser COMMAND ${STIPPLE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tests/preview_browser_test.py
    --stipple $<TARGET_FILE:stipple> --image ${CMAKE_CURRENT_SOURCE_DIR}/samples/camera.png --latency-runs 1
    --png-200k-runs 0 --svg-20k-runs 0)
  set_tests_properties(preview_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 COST 60)
endif()


# The layers (cmake/stipple_layers.cmake): every #include within the table, no cycle;
# and the check itself on made-up trees with a wrong include or a cycle.
find_program(STIPPLE_PYTHON3 NAMES python3 REQUIRED)
add_test(NAME layering COMMAND ${STIPPLE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_layers.py
  ${CMAKE_BINARY_DIR}/stipple_layers.txt ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME layering_checker COMMAND ${STIPPLE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_layers_test.py)

# Install into a scratch prefix, then build examples/find_package against it twice:
# with find_package(stipple), and with pkg-config's flags; run both.
add_test(NAME install_find_package COMMAND ${CMAKE_COMMAND}
  -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
  -DSCRATCH=${CMAKE_BINARY_DIR}/install-package-test -DCXX=${CMAKE_CXX_COMPILER}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/install_test.cmake)
# Not beside python_module_install: both `cmake --install` this build (its install_manifest.txt).
set_tests_properties(install_find_package PROPERTIES TIMEOUT 600 COST 10 RESOURCE_LOCK stipple_install)
endif()

if(STIPPLE_PYTHON)
  add_subdirectory(python)
endif()

if(STIPPLE_BUILD_BENCHMARKS)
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
  src/io/image_codec.cpp src/io/linear_light.cpp src/io/sample_decoding.cpp src/io/direct_readers.cpp
  src/io/png_reader.cpp src/io/jpeg_reader.cpp)
  add_library(stipple_fuzz_reach STATIC ${STIPPLE_FUZZ_REACH})
  target_include_directories(stipple_fuzz_reach PUBLIC src ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(stipple_fuzz_reach SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(stipple_fuzz_reach PUBLIC stipple_core ${OpenCV_LIBS} OpenImageIO::OpenImageIO Threads::Threads
    PNG::PNG JPEG::JPEG)
  foreach(source ${STIPPLE_FUZZ_SOURCES})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE stipple_oiio_objects stipple_fuzz_reach)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
