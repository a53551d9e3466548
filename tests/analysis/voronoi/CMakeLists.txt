granvdw_test(voronoi_test SOURCES voronoi_test.cpp LIBS granvdw_voronoi)
