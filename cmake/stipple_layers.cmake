# One library per source folder, and the table of which folder may use which.
#
# stipple_layer(NAME FOLDER <dir> [HEADER_ONLY] [STANDARD_ONLY] [PUBLIC layers...] [PRIVATE layers...]
#               [LIBS_PUBLIC targets...] [LIBS_PRIVATE targets...] [EXCLUDE regex])
# makes the target stipple_<NAME> from <dir>/*.cpp. The layers a folder names are
# the only ones its sources may include (the headers of their PUBLIC layers come
# along); a STANDARD_ONLY layer includes no library's header besides the standard
# library's (the core, the model). cmake/check_layers.py holds every #include to that
# table, written to ${CMAKE_BINARY_DIR}/stipple_layers.txt, and finds cycles.
set_property(GLOBAL PROPERTY STIPPLE_LAYER_TABLE "")

function(stipple_layer NAME)
  cmake_parse_arguments(L "HEADER_ONLY;STANDARD_ONLY" "FOLDER;EXCLUDE" "PUBLIC;PRIVATE;LIBS_PUBLIC;LIBS_PRIVATE" ${ARGN})
  set(target stipple_${NAME})
  set(scope PUBLIC)
  if(L_HEADER_ONLY)
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
    target_include_directories(${target} INTERFACE $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src>)
  else()
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${L_FOLDER}/*.cpp)
    if(L_EXCLUDE)
      list(FILTER sources EXCLUDE REGEX "${L_EXCLUDE}")
    endif()
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src>
                                                $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>)
    # The static libraries go into the Python extension, a shared object.
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
  foreach(dep ${L_PUBLIC})
    target_link_libraries(${target} ${scope} stipple_${dep})
  endforeach()
  if(L_LIBS_PUBLIC)
    target_link_libraries(${target} ${scope} ${L_LIBS_PUBLIC})
  endif()
  if(NOT L_HEADER_ONLY)
    foreach(dep ${L_PRIVATE})
      target_link_libraries(${target} PRIVATE stipple_${dep})
    endforeach()
    if(L_LIBS_PRIVATE)
      target_link_libraries(${target} PRIVATE ${L_LIBS_PRIVATE})
    endif()
  endif()
  string(REPLACE ";" " " public "${L_PUBLIC}")
  string(REPLACE ";" " " private "${L_PRIVATE}")
  set(flags "")
  if(L_STANDARD_ONLY)
    set(flags " standard-only")
  endif()
  set_property(GLOBAL APPEND_STRING PROPERTY STIPPLE_LAYER_TABLE
    "${NAME} ${L_FOLDER}${flags} public: ${public} private: ${private}\n")
endfunction()

function(stipple_write_layer_table)
  get_property(table GLOBAL PROPERTY STIPPLE_LAYER_TABLE)
  file(WRITE ${CMAKE_BINARY_DIR}/stipple_layers.txt
    "# layer folder [standard-only] public: layers... private: layers... (written by cmake/stipple_layers.cmake)\n${table}")
endfunction()
