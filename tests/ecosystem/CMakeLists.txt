# What other programs make of our files and the installed tree (README,
# "Other tools"): ParaView through the XDMF files (skipped without pvpython
# and xvfb-run: WITH_PARAVIEW=1 scripts/install-deps), ASE reading the
# extended XYZ, the installed sweep, the SLURM profiles, the plotting scripts.
function(eco_test name module)
  add_test(NAME ecosystem_${name} COMMAND ${PYTHON3_DEBIAN} -m unittest -v ${module}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(ecosystem_${name} PROPERTIES ENVIRONMENT "${PY_TEST_ENV}" TIMEOUT 300 ${ARGN})
endfunction()
eco_test(xdmf test_xdmf.XdmfFiles)
eco_test(paraview test_xdmf.ParaView SKIP_REGULAR_EXPRESSION "skipped '")
eco_test(extxyz test_extxyz)
add_test(NAME ecosystem_install
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install)
set_tests_properties(ecosystem_install PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
eco_test(slurm test_slurm)
eco_test(plots test_plots)
