granvdw_test(analyze_cli_test
  SOURCES frame_selection_test.cpp h5md_units_test.cpp io_test.cpp output_file_test.cpp pipeline_test.cpp
          trajectory_observables_test.cpp
  LIBS granvdw_analyze_cli)

# End to end: granvdw-analyze on files written by granvdw-sim and by h5py
# (Debian's python3, as in tests/cli).
add_test(NAME analyze_cli_end_to_end
         COMMAND ${PYTHON3_DEBIAN} -m unittest -v test_analyze
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(analyze_cli_end_to_end PROPERTIES ENVIRONMENT
  "GRANVDW_ANALYZE=$<TARGET_FILE:granvdw-analyze>;GRANVDW_SIM=$<TARGET_FILE:granvdw-sim>;\
GRANVDW_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")

# H5MD files as other programs write them, and output paths (table-driven).
add_test(NAME analyze_h5md_corpus
         COMMAND ${PYTHON3_DEBIAN} -m unittest -v test_h5md_corpus
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(analyze_h5md_corpus PROPERTIES ENVIRONMENT
  "GRANVDW_ANALYZE=$<TARGET_FILE:granvdw-analyze>;GRANVDW_SIM=$<TARGET_FILE:granvdw-sim>;\
GRANVDW_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")

# Other programs' trajectories: LAMMPS text dumps (fixtures from a real lmp
# run; lmp run again where installed) and MDAnalysis's H5MDWriter, each against
# our own H5MD of the same frames.
foreach(name lammps_dump mdanalysis_h5md)
  add_test(NAME analyze_${name}
           COMMAND ${PYTHON3_DEBIAN} -m unittest -v test_${name}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(analyze_${name} PROPERTIES ENVIRONMENT
    "GRANVDW_ANALYZE=$<TARGET_FILE:granvdw-analyze>;GRANVDW_SIM=$<TARGET_FILE:granvdw-sim>;\
GRANVDW_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
endforeach()
