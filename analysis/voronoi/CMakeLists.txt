# Voronoi local filling fraction (physics.md section 5), from CGAL's Delaunay
# triangulation.
target_sources(granvdw_analysis PRIVATE voronoi.cpp)
