# The sweep workflow (workflow/, scripts/sweep, docs/phases.md): the points a
# sweep file makes, and a tiny sweep through Snakemake for real (about 30 s;
# skipped without snakemake or Debian's matplotlib).
add_test(NAME sweep_plan COMMAND ${PYTHON3_DEBIAN} -m unittest -v test_sweep_plan
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(sweep_plan PROPERTIES ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
add_test(NAME sweep_workflow
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_sweep_test.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(sweep_workflow PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
