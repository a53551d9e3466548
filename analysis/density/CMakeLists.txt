# Histograms, g(r) and density profiles (the profiles' spectra by FFTW, whose
# plan type their header holds).
granvdw_family(density SOURCES histogram.cpp profile.cpp rdf.cpp PUBLIC granvdw_frame PkgConfig::FFTW3)
