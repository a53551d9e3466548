# sources of the order family: target_sources(granvdw_analysis PRIVATE ...)
