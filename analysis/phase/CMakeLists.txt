# sources of the phase family: target_sources(granvdw_analysis PRIVATE ...)
