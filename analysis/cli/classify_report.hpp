#pragma once
// The JSON report of granvdw-analyze classify --json, shared with the Python
// module (python/) so that both hand out the same document.
#include <string>

#include "phase/phase_thresholds.hpp"
#include "phase/run_classifier.hpp"

namespace granvdw {

// `protocol` empty: the run's init mode; `start_amplitude` NaN when unknown.
std::string classify_json_report(const RunClassifier& run, const std::string& protocol, double start_amplitude,
                                 const PhaseThresholds& thresholds);

}  // namespace granvdw
