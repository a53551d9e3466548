# tests of the phase family: granvdw_test(NAME SOURCES ... LIBS granvdw_analysis)
