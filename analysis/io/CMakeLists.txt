# Writers of the analyzer's outputs (CSV, HDF5, extended XYZ, JSON); part of
# granvdw_analysis.
target_sources(granvdw_analysis PRIVATE
  extended_xyz.cpp
  json_writer.cpp
  output_file.cpp
  results_file.cpp
  table.cpp
  text_writer.cpp
)
