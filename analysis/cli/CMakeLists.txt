# granvdw-analyze: one file per subcommand (cmd_*.cpp, registered in main.cpp)
# over shared pieces (options, frame selection, the per-frame loop, the
# observables accumulator). All but main.cpp form granvdw_analyze_cli, which
# tests and benchmarks link.

add_library(granvdw_analyze_cli STATIC
  cmd_classify.cpp
  cmd_predict.cpp
  cmd_table.cpp
  cmd_observables.cpp
  cmd_particles.cpp
  cmd_xdmf.cpp
  cmd_xyz.cpp
  frame_selection.cpp
  observables_output.cpp
  options.cpp
  particle_fields.cpp
  progress.cpp
  trajectory_input.cpp
  trajectory_observables.cpp
)
target_include_directories(granvdw_analyze_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(granvdw_analyze_cli PUBLIC granvdw_analysis CLI11::CLI11)

add_executable(granvdw-analyze main.cpp)
target_link_libraries(granvdw-analyze PRIVATE granvdw_analyze_cli granvdw_analysis CLI11::CLI11)
install(TARGETS granvdw-analyze RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
