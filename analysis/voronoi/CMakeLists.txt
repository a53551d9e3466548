# Voronoi local filling fraction (docs/model.md section 5), from CGAL's Delaunay
# triangulation.
granvdw_family(voronoi SOURCES voronoi.cpp PUBLIC granvdw_frame PRIVATE CGAL::CGAL)
