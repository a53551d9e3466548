granvdw_test(test_config SOURCES config_test.cpp LIBS granvdw_common)
granvdw_test(test_neighbor_list SOURCES neighbor_list_test.cpp LIBS granvdw_common)
