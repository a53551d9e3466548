# Writers of the analyzer's outputs (CSV, HDF5, extended XYZ, JSON).
granvdw_family(io SOURCES extended_xyz.cpp json_writer.cpp results_file.cpp table.cpp text_writer.cpp)
