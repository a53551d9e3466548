# One library per analysis family (freud style), each linking only what its
# formulas need: order GSL, voronoi CGAL, density FFTW, phase toml++ and GSL.
# Tests link the family they test; granvdw_analysis is all of them, for the
# command line, the Python module and the benchmarks.
set(GRANVDW_ANALYSIS_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# granvdw_family(name SOURCES a.cpp ... [PUBLIC lib ...] [PRIVATE lib ...]):
# the static library granvdw_<name>, its headers included as "<family>/x.hpp".
function(granvdw_family name)
  cmake_parse_arguments(F "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(granvdw_${name} STATIC ${F_SOURCES})
  target_include_directories(granvdw_${name} PUBLIC ${GRANVDW_ANALYSIS_DIR})
  target_link_libraries(granvdw_${name} PUBLIC granvdw_common ${F_PUBLIC} PRIVATE ${F_PRIVATE})
endfunction()

granvdw_family(frame SOURCES frame.cpp)

add_subdirectory(order)
add_subdirectory(cluster)
add_subdirectory(voronoi)
add_subdirectory(density)
add_subdirectory(io)
# The per-frame pipeline: bonds, Steinhardt, connections, clusters, Voronoi.
granvdw_family(pipeline SOURCES pipeline.cpp PUBLIC granvdw_order granvdw_cluster granvdw_voronoi)
add_subdirectory(phase)

set(GRANVDW_ANALYSIS_FAMILIES granvdw_frame granvdw_order granvdw_cluster granvdw_voronoi granvdw_density
    granvdw_io granvdw_pipeline granvdw_phase CACHE INTERNAL "the analysis family libraries")
add_library(granvdw_analysis INTERFACE)
target_link_libraries(granvdw_analysis INTERFACE ${GRANVDW_ANALYSIS_FAMILIES})

add_subdirectory(cli)
