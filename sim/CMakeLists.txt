add_library(granvdw_sim STATIC
  cell_order.cpp
  checkpoint.cpp
  cost.cpp
  chunks.cpp
  forces.cpp
  guard.cpp
  init.cpp
  output_lock.cpp
  progress.cpp
  reference_forces.cpp
  run.cpp
  signals.cpp
  simulation.cpp
  state.cpp
  thermo.cpp
  verlet_list.cpp
)
target_include_directories(granvdw_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(granvdw_sim PUBLIC granvdw_common)
# The force and move loops vectorise only if GCC may compute both arms of a
# select: sqrt need not set errno, and floating-point exceptions do not trap
# (nothing here enables traps or reads the flags). Neither flag changes a
# result, unlike -ffast-math; the trajectories stay bit for bit.
target_compile_options(granvdw_sim PRIVATE -fno-math-errno -fno-trapping-math)

add_executable(granvdw-sim main.cpp)
target_link_libraries(granvdw-sim PRIVATE granvdw_sim CLI11::CLI11)
install(TARGETS granvdw-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
