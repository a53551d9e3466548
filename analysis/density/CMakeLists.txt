# sources of the density family: target_sources(granvdw_analysis PRIVATE ...)
