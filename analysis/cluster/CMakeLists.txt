# sources of the cluster family: target_sources(granvdw_analysis PRIVATE ...)
