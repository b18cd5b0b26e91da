# The Python module `stipple` (docs/python.md): pybind11 bindings over stipple_adapters.
# Debian's interpreter, whose python3-numpy and python3-pytest the module and its
# tests use; a python3 earlier on PATH (pyenv, a venv) has neither. Override with
# -DPython3_EXECUTABLE=...
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)  # finds the Python3 above (pybind11's FindPython mode)

file(GLOB STIPPLE_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# NO_EXTRAS: no LTO (the work is in the static libraries, built without it) and no strip.
pybind11_add_module(stipple_python NO_EXTRAS ${STIPPLE_PYTHON_SOURCES})
set_target_properties(stipple_python PROPERTIES OUTPUT_NAME stipple)
# The image reader linked in (as the tests link it): a Python module has no fixed place
# relative to stipple_oiio.so.
target_link_libraries(stipple_python PRIVATE stipple_oiio_objects stipple_adapters)

# The interpreter's own site-packages (Debian: /usr/local/lib/python3.11/dist-packages, on its
# sys.path). Under the install prefix it is kept relative, so that --prefix moves it along.
if(NOT DEFINED STIPPLE_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                  OUTPUT_VARIABLE STIPPLE_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
  string(FIND "${STIPPLE_PYTHON_SITE}/" "${CMAKE_INSTALL_PREFIX}/" under_prefix)
  if(under_prefix EQUAL 0)
    file(RELATIVE_PATH STIPPLE_PYTHON_SITE ${CMAKE_INSTALL_PREFIX} ${STIPPLE_PYTHON_SITE})
  endif()
  set(STIPPLE_PYTHON_INSTALL_DIR ${STIPPLE_PYTHON_SITE} CACHE PATH "Where cmake --install puts the Python module")
endif()
install(TARGETS stipple_python LIBRARY DESTINATION ${STIPPLE_PYTHON_INSTALL_DIR})

# pytest from ctest: the module as built, the command line beside it, the example script.
add_test(NAME python_module
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
set_tests_properties(python_module PROPERTIES TIMEOUT 900 COST 50 ENVIRONMENT
  "PYTHONPATH=$<TARGET_FILE_DIR:stipple_python>;STIPPLE_EXE=$<TARGET_FILE:stipple>;STIPPLE_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")

# cmake --install puts an importable module where the interpreter looks (into a scratch prefix here).
if(NOT IS_ABSOLUTE ${STIPPLE_PYTHON_INSTALL_DIR})
  set(prefix ${CMAKE_CURRENT_BINARY_DIR}/install-test)
  add_test(NAME python_module_install
           COMMAND sh -c "rm -rf \"$0\" && mkdir -p \"$0\" && cd \"$0\" && \"$1\" --install \"$2\" --prefix \"$0\" >/dev/null && PYTHONPATH=\"$0/$3\" \"$4\" -c \"import numpy, stipple; assert stipple.__file__.startswith('$0/$3/'), stipple.__file__; assert len(stipple.sample(numpy.ones((64, 64), numpy.float32), n=100)) == 100\""
                   ${prefix} ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${STIPPLE_PYTHON_INSTALL_DIR} ${Python3_EXECUTABLE})
  set_tests_properties(python_module_install PROPERTIES RESOURCE_LOCK stipple_install)
endif()
