# ctest's install_find_package: cmake --install into SCRATCH/prefix, then the example of
# examples/find_package configured, built and run against it with find_package(stipple),
# and compiled once more with pkg-config's flags alone. The installed binary runs too,
# and opens its image module from where it was installed.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "${command}: exit ${status}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

function(expect_points text)
  if(NOT text MATCHES "^points 5000 left ([0-9]+) right ([0-9]+)\n$")
    message(FATAL_ERROR "example printed '${text}', not 'points 5000 left L right R'")
  endif()
  # I = x: the right half holds 3/4 of the importance, so about 3750 of the points.
  if(CMAKE_MATCH_2 LESS 3600 OR CMAKE_MATCH_2 GREATER 3900)
    message(FATAL_ERROR "example placed ${CMAKE_MATCH_2} of 5000 points in the right half, not about 3750")
  endif()
endfunction()

set(prefix ${SCRATCH}/prefix)
file(REMOVE_RECURSE ${SCRATCH})
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(file bin/stipple include/stipple/core/sampler.hpp)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "cmake --install left out ${file}")
  endif()
endforeach()
file(GLOB_RECURSE config ${prefix}/*/stippleConfig.cmake)
file(GLOB_RECURSE pc ${prefix}/*/stipple.pc)
file(GLOB_RECURSE module ${prefix}/*/stipple_oiio.so)
if(NOT config OR NOT pc OR NOT module)
  message(FATAL_ERROR "cmake --install left out stippleConfig.cmake, stipple.pc or stipple_oiio.so")
endif()

# The installed binary reads an image through the installed module.
run(${prefix}/bin/stipple ${SOURCE_DIR}/samples/camera.png -n 200 -o ${SCRATCH}/out.csv -q)
file(STRINGS ${SCRATCH}/out.csv rows)
list(LENGTH rows count)
if(count LESS 200)
  message(FATAL_ERROR "the installed stipple wrote ${count} rows for 200 points")
endif()

# find_package(stipple), outside the tree.
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/find_package -B ${SCRATCH}/example
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX})
run(${CMAKE_COMMAND} --build ${SCRATCH}/example)
run(${SCRATCH}/example/sample_points)
expect_points("${out}")

# pkg-config: the same source with the flags stipple.pc gives.
get_filename_component(pcdir ${pc} DIRECTORY)
set(ENV{PKG_CONFIG_PATH} ${pcdir})
run(pkg-config --cflags --libs stipple)
string(STRIP "${out}" flags)
separate_arguments(flags UNIX_COMMAND "${flags}")
run(${CXX} -O2 ${SOURCE_DIR}/examples/find_package/main.cpp ${flags} -o ${SCRATCH}/sample_points_pc)
run(${SCRATCH}/sample_points_pc)
expect_points("${out}")
message(STATUS "installed, found, built and ran: ${out}")
