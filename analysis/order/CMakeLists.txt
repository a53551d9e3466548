target_sources(granvdw_analysis PRIVATE steinhardt.cpp connection.cpp)
