target_sources(granvdw_analysis PRIVATE
  histogram.cpp
  profile.cpp
  rdf.cpp
)
