# The granvdw Python module against the CLI it wraps: same frames, same
# numbers, same classification, same errors.
if(NOT TARGET granvdw_python)
  return()
endif()
add_test(NAME python_module
         COMMAND ${PYTHON3_DEBIAN} -m unittest -v test_module
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_module PROPERTIES ENVIRONMENT
  "PYTHONPATH=$<TARGET_FILE_DIR:granvdw_python>/..;${PY_TEST_ENV};OMP_NUM_THREADS=2")
