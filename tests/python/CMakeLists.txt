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

# The example notebook (docs/examples/first-look.ipynb) executed as a user
# would, on a small state of the labelled corpus.
find_program(JUPYTER_NBCONVERT jupyter-nbconvert)
if(JUPYTER_NBCONVERT)
  add_test(NAME docs_notebook
           COMMAND ${JUPYTER_NBCONVERT} --to notebook --execute ${PROJECT_SOURCE_DIR}/docs/examples/first-look.ipynb
                   --output-dir ${CMAKE_CURRENT_BINARY_DIR} --output first-look.executed)
  set_tests_properties(docs_notebook PROPERTIES ENVIRONMENT
    "PYTHONPATH=$<TARGET_FILE_DIR:granvdw_python>/..;GRANVDW_EXAMPLE_RUN=${PROJECT_SOURCE_DIR}/tests/analysis/phase/corpus/sim-L40-A0.40-h0.20-dt2.h5;OMP_NUM_THREADS=2;PYDEVD_DISABLE_FILE_VALIDATION=1")
endif()
