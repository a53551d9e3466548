add_library(granvdw_common
  src/config.cpp
  src/h5md_reader.cpp
  src/h5md_units.cpp
  src/h5md_writer.cpp
  src/hdf5.cpp
  src/lammps_dump_reader.cpp
  src/log.cpp
  src/neighbor_list.cpp
  src/output_file.cpp
  src/params.cpp
  src/status_line.cpp
  src/trajectory_reader.cpp
  src/xdmf_writer.cpp
)
target_include_directories(granvdw_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(granvdw_common PUBLIC GRANVDW_VERSION="${PROJECT_VERSION}")
# hdf5::hdf5: FindHDF5's imported target (CMake >= 3.19), its headers SYSTEM.
target_link_libraries(granvdw_common PUBLIC hdf5::hdf5 OpenMP::OpenMP_CXX ZLIB::ZLIB
                      PRIVATE tomlplusplus::tomlplusplus)
