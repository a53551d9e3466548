# libFuzzer targets (GRANVDW_FUZZ=ON, clang); run by tests/fuzz/run.sh.
foreach(target fuzz_config fuzz_h5md_reader fuzz_h5md_raw fuzz_lammps_dump)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE granvdw_common)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
