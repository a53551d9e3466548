granvdw_family(cluster SOURCES solid_clusters.cpp)
