# The granvdw Python module (docs/python.md): pybind11 bindings over the same
# libraries granvdw-analyze links, so the module and the CLI cannot disagree.
# Built when pybind11 is found (and GRANVDW_SANITIZE is off);
# GRANVDW_PYTHON=OFF skips it, ON without pybind11 is an error.
if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  # The Debian interpreter, whose headers (python3-dev) and site-packages
  # path match; a python3 earlier on PATH (pyenv, venv) would not.
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the granvdw module is built for")
endif()
find_package(pybind11 CONFIG QUIET)
# Off by default under the sanitizers: an ASan-built extension does not load
# into an uninstrumented interpreter (the runtime must come first).
set(granvdw_python_default OFF)
if(pybind11_FOUND AND NOT GRANVDW_SANITIZE)
  set(granvdw_python_default ON)
endif()
option(GRANVDW_PYTHON "Build the granvdw Python module (needs pybind11, python3-dev)" ${granvdw_python_default})
if(NOT GRANVDW_PYTHON)
  return()
endif()
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "GRANVDW_PYTHON=ON needs pybind11 (Debian: pybind11-dev python3-dev)")
endif()

# The static libraries end up in a shared object.
set_target_properties(granvdw_common ${GRANVDW_ANALYSIS_FAMILIES} granvdw_analyze_cli
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)

pybind11_add_module(granvdw_python MODULE analysis_bindings.cpp trajectory_bindings.cpp)
set_target_properties(granvdw_python PROPERTIES
  OUTPUT_NAME _granvdw
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/granvdw)
target_link_libraries(granvdw_python PRIVATE granvdw_analyze_cli granvdw_analysis)

# The pure-Python layer sits beside the extension, so build/python is an
# importable tree (PYTHONPATH=build/python) as well as the installed one.
configure_file(granvdw/__init__.py ${CMAKE_CURRENT_BINARY_DIR}/granvdw/__init__.py COPYONLY)

# Debian's layout for modules outside the distribution's own packages.
set(GRANVDW_PYTHON_INSTALL_DIR "lib/python3/dist-packages"
    CACHE STRING "Install directory of the granvdw package, relative to the prefix")
install(TARGETS granvdw_python LIBRARY DESTINATION ${GRANVDW_PYTHON_INSTALL_DIR}/granvdw)
install(FILES granvdw/__init__.py DESTINATION ${GRANVDW_PYTHON_INSTALL_DIR}/granvdw)
