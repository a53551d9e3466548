# Phase classification (physics.md section 6, docs/phases.md): evidence,
# steady-state test, criteria, the run classifier, the phase-diagram table,
# the energy-scale map and the RCP-G/PC-G boundary fit.
target_sources(granvdw_analysis PRIVATE
  boundary_fit.cpp
  energy_scale.cpp
  first_shell.cpp
  frame_spacing.cpp
  phase_classifier.cpp
  phase_evidence.cpp
  phase_table.cpp
  phase_thresholds.cpp
  plug_motion.cpp
  run_classifier.cpp
  steady_state.cpp
)
# Threshold files are TOML.
target_link_libraries(granvdw_analysis PRIVATE tomlplusplus::tomlplusplus)
