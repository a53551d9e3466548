# tests of the order family: granvdw_test(NAME SOURCES ... LIBS granvdw_analysis)
