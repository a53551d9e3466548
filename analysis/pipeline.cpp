#include "pipeline.hpp"

#include <cmath>
#include <string>

#include "granvdw/error.hpp"

namespace granvdw {

FrameAnalysis::FrameAnalysis(const AnalysisSettings& settings)
    : settings_(settings), order_({4, 6}), connection_(settings.d_c, settings.xi_min) {
  if (!(settings.rc > 0) || !std::isfinite(settings.rc))
    fail("FrameAnalysis", "r_c must be a positive multiple of the diameter");
}

void FrameAnalysis::compute(const Frame& frame) {
  if (!(frame.diameter > 0))
    fail("frame step " + std::to_string(frame.step), "the particle diameter must be positive");
  cutoff_ = settings_.rc * frame.diameter;
  build_neighbor_list(frame.x, frame.y, frame.z, frame.box, cutoff_, neighbors_);
  coordination_.resize(frame.size());
  for (std::size_t i = 0; i < frame.size(); ++i) coordination_[i] = static_cast<int>(neighbors_.count(i));
  order_.compute(frame, neighbors_);
  connection_.compute(order_, neighbors_);
  clusters_.compute(connection_.solid(), neighbors_);
  voronoi_.compute(frame);
}

}  // namespace granvdw
