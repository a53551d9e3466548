# tests of the density family: granvdw_test(NAME SOURCES ... LIBS granvdw_analysis)
