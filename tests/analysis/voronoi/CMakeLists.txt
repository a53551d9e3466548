# tests of the voronoi family: granvdw_test(NAME SOURCES ... LIBS granvdw_analysis)
