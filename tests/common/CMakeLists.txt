granvdw_test(config_test SOURCES config_test.cpp LIBS granvdw_common)
granvdw_test(neighbor_list_test SOURCES neighbor_list_test.cpp LIBS granvdw_common)
granvdw_test(reader_files_test SOURCES reader_files_test.cpp LIBS granvdw_common)
