# The helpers that make docs/validation.md's tables and series
# (data/validation/*.py), against constructed frames and the analyzer.
add_test(NAME validation_scripts COMMAND ${PYTHON3_DEBIAN} -m unittest -v test_validation_scripts
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(validation_scripts PROPERTIES TIMEOUT 300 ENVIRONMENT "${PY_TEST_ENV}")
