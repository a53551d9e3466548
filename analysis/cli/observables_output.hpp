#pragma once
// The three forms of the observables command's results: the HDF5 file (every
// series, distribution, g(r) and profile, with units and descriptions; the
// layout is in docs/analysis.md), plain CSV tables in a directory, and a JSON
// summary (frame means of the series and the averaged-distribution results).
#include <string>

#include "trajectory_input.hpp"
#include "trajectory_observables.hpp"

namespace granvdw {

void write_observables_hdf5(const std::string& path, const TrajectoryInput& input,
                            const TrajectoryObservables& obs);
// Creates `directory` if needed; frames.csv, distribution_NAME.csv,
// distribution_NAME_frames.csv, rdf.csv, profile_x.csv, profile_z.csv,
// modes_x.csv, modes_z.csv.
void write_observables_csv(const std::string& directory, const TrajectoryObservables& obs);
std::string observables_json(const TrajectoryInput& input, const TrajectoryObservables& obs);

}  // namespace granvdw
