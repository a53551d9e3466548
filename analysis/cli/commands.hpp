#pragma once
// The subcommands of granvdw-analyze. Each file cmd_NAME.cpp registers one
// with add_NAME_command(app): its options, and a callback that runs it and
// throws granvdw::Error on failure (main() prints it and exits non-zero).
#include <CLI/CLI.hpp>

namespace granvdw {

void add_particles_command(CLI::App& app);    // per-particle CSV
void add_observables_command(CLI::App& app);  // per-frame series and distributions (HDF5, CSV, JSON)
void add_xyz_command(CLI::App& app);          // extended XYZ for OVITO
void add_xdmf_command(CLI::App& app);         // XDMF (+ per-particle HDF5) for ParaView
void add_classify_command(CLI::App& app);     // phase label with evidence and margin
void add_table_command(CLI::App& app);        // phase-diagram table of many runs
void add_predict_command(CLI::App& app);      // energy-scale map ln(T_g/U_vdw)

}  // namespace granvdw
