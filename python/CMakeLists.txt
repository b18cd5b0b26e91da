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
target_link_libraries(stipple_python PRIVATE stipple_adapters)

# The interpreter's own site-packages for this prefix (Debian: /usr/local/lib/python3.11/dist-packages).
if(NOT DEFINED STIPPLE_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c
            "import sysconfig; print(sysconfig.get_path('platlib', vars={'base': '${CMAKE_INSTALL_PREFIX}', 'platbase': '${CMAKE_INSTALL_PREFIX}'}))"
    OUTPUT_VARIABLE STIPPLE_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
  set(STIPPLE_PYTHON_INSTALL_DIR ${STIPPLE_PYTHON_SITE} CACHE PATH "Where cmake --install puts the Python module")
endif()
install(TARGETS stipple_python LIBRARY DESTINATION ${STIPPLE_PYTHON_INSTALL_DIR})

# pytest from ctest: the module as built, the command line beside it, the example script.
add_test(NAME python_module
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
set_tests_properties(python_module PROPERTIES TIMEOUT 900 ENVIRONMENT
  "PYTHONPATH=$<TARGET_FILE_DIR:stipple_python>;STIPPLE_EXE=$<TARGET_FILE:stipple>;STIPPLE_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
