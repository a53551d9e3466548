# One folder per analysis family (freud style); each adds its sources to the
# granvdw_analysis library in its own CMakeLists.txt.
add_library(granvdw_analysis STATIC frame.cpp pipeline.cpp)
target_include_directories(granvdw_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(granvdw_analysis PUBLIC granvdw_common GSL::gsl PkgConfig::FFTW3 CGAL::CGAL)

add_subdirectory(order)
add_subdirectory(cluster)
add_subdirectory(voronoi)
add_subdirectory(density)
add_subdirectory(phase)
add_subdirectory(io)
add_subdirectory(cli)
