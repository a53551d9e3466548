# Phase classification (docs/model.md section 6, docs/phases.md): evidence,
# steady-state test, criteria, the run classifier, the phase-diagram table,
# the energy-scale map and the RCP-G/PC-G boundary fit (GSL's nonlinear
# least squares); threshold files are TOML.
granvdw_family(phase
  SOURCES
    boundary_fit.cpp
    energy_scale.cpp
    first_shell.cpp
    frame_spacing.cpp
    label_series.cpp
    phase_classifier.cpp
    phase_evidence.cpp
    phase_table.cpp
    phase_thresholds.cpp
    plug_motion.cpp
    run_classifier.cpp
    steady_state.cpp
  PUBLIC granvdw_pipeline granvdw_density granvdw_io
  PRIVATE GSL::gsl tomlplusplus::tomlplusplus)
