granvdw_test(test_collision SOURCES collision_test.cpp LIBS granvdw_sim)
granvdw_test(test_vdw SOURCES vdw_test.cpp LIBS granvdw_sim)
granvdw_test(test_energy SOURCES energy_test.cpp LIBS granvdw_sim)
granvdw_test(test_determinism SOURCES determinism_test.cpp LIBS granvdw_sim)
