granvdw_test(test_collision SOURCES collision_test.cpp LIBS granvdw_sim)
granvdw_test(test_vdw SOURCES vdw_test.cpp LIBS granvdw_sim)
granvdw_test(test_energy SOURCES energy_test.cpp LIBS granvdw_sim)
granvdw_test(test_determinism SOURCES determinism_test.cpp LIBS granvdw_sim)
granvdw_test(test_init SOURCES init_test.cpp LIBS granvdw_sim)
granvdw_test(test_chunks SOURCES chunks_test.cpp LIBS granvdw_sim)
granvdw_test(test_cell_order SOURCES cell_order_test.cpp LIBS granvdw_sim)
granvdw_test(test_guard SOURCES guard_test.cpp LIBS granvdw_sim)
granvdw_test(test_dense SOURCES dense_test.cpp LIBS granvdw_sim)

# The force kernels against the all-pairs reference: once as shipped (the
# clone chosen at load time), and once per clone, forces.cpp compiled with
# that clone only (the load-time choice cannot be forced otherwise). The
# executables' own forces.o takes the place of the library's.
granvdw_test(test_reference_forces SOURCES reference_forces_test.cpp LIBS granvdw_sim)
foreach(clone AVX512F AVX2 BASELINE)
  string(TOLOWER ${clone} name)
  granvdw_test(test_reference_forces_${name}
    SOURCES reference_forces_test.cpp ${PROJECT_SOURCE_DIR}/sim/forces.cpp LIBS granvdw_sim)
  target_compile_definitions(test_reference_forces_${name} PRIVATE GRANVDW_CLONE_${clone})
  target_compile_options(test_reference_forces_${name} PRIVATE -fno-math-errno -fno-trapping-math)
endforeach()
granvdw_test(test_force_law SOURCES force_law_test.cpp LIBS granvdw_sim)
