# tests of the cluster family: granvdw_test(NAME SOURCES ... LIBS granvdw_analysis)
