granvdw_test(collision_test SOURCES collision_test.cpp LIBS granvdw_sim)
granvdw_test(vdw_test SOURCES vdw_test.cpp LIBS granvdw_sim)
granvdw_test(energy_test SOURCES energy_test.cpp LIBS granvdw_sim)
granvdw_test(determinism_test SOURCES determinism_test.cpp LIBS granvdw_sim)
granvdw_test(init_test SOURCES init_test.cpp LIBS granvdw_sim)
granvdw_test(chunks_test SOURCES chunks_test.cpp LIBS granvdw_sim)
granvdw_test(cell_order_test SOURCES cell_order_test.cpp LIBS granvdw_sim)
granvdw_test(guard_test SOURCES guard_test.cpp LIBS granvdw_sim)
granvdw_test(cost_test SOURCES cost_test.cpp LIBS granvdw_sim)
granvdw_test(dense_test SOURCES dense_test.cpp LIBS granvdw_sim)

# The force kernels against the all-pairs reference: once as shipped (the
# clone chosen at load time), and once per clone, forces.cpp compiled with
# that clone only (the load-time choice cannot be forced otherwise). The
# executables' own forces.o takes the place of the library's.
granvdw_test(reference_forces_test SOURCES reference_forces_test.cpp LIBS granvdw_sim)
foreach(clone AVX512F AVX2 BASELINE)
  string(TOLOWER ${clone} name)
  granvdw_test(reference_forces_test_${name}
    SOURCES reference_forces_test.cpp ${PROJECT_SOURCE_DIR}/sim/forces.cpp LIBS granvdw_sim)
  target_compile_definitions(reference_forces_test_${name} PRIVATE GRANVDW_CLONE_${clone})
  target_compile_options(reference_forces_test_${name} PRIVATE -fno-math-errno -fno-trapping-math)
endforeach()
granvdw_test(force_law_test SOURCES force_law_test.cpp LIBS granvdw_sim)
