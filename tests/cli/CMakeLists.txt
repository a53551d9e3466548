# End-to-end tests of the executables, written in Python against Debian's
# h5py: they read our files the way any other H5MD reader would.
foreach(t h5md_layout run_control sim_files bad_input live_read)
  add_test(NAME cli_${t}
           COMMAND ${PYTHON3_DEBIAN} -m unittest -v test_${t}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(cli_${t} PROPERTIES ENVIRONMENT "${PY_TEST_ENV}")
endforeach()
