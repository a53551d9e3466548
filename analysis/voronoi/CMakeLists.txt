# sources of the voronoi family: target_sources(granvdw_analysis PRIVATE ...)
