# The granvdw Python module against the CLI it wraps: same frames, same
# numbers, same classification, same errors.
if(NOT TARGET granvdw_python)
  return()
endif()
add_test(NAME python_module
         COMMAND ${PYTHON3_DEBIAN} -m unittest -v test_module
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_module PROPERTIES ENVIRONMENT
  "PYTHONPATH=$<TARGET_FILE_DIR:granvdw_python>/..;GRANVDW_SIM=$<TARGET_FILE:granvdw-sim>;GRANVDW_ANALYZE=$<TARGET_FILE:granvdw-analyze>;GRANVDW_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1;OMP_NUM_THREADS=2")
