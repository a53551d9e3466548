#include "phase/label_series.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "granvdw/error.hpp"
#include "granvdw/trajectory_reader.hpp"

namespace granvdw {

LabelSeries::LabelSeries(ClassifyOptions options, double window) : options_(std::move(options)), window_(window) {
  if (!(window_ > 0) || !std::isfinite(window_)) fail("--series", "the window must be a positive time in s");
  if (!options_.spacing) options_.spacing_time = std::min(options_.spacing_time, window_ / 4);
  options_.from_step.reset();
  options_.until_step.reset();
}

void LabelSeries::compute(const std::string& path) {
  windows_.clear();
  double t_first = 0, t_last = 0;
  {
    ReaderOptions how = options_.input;
    how.diameter = options_.diameter;
    const auto reader = open_trajectory(path, how);
    if (reader->n_frames() == 0) fail(path, "holds no complete frame");
    t_first = reader->time(0);
    t_last = reader->time(reader->n_frames() - 1);
  }
  // Windows (t0, t1] end on the last frame, so the newest state is always a
  // full window; the first one, [t_first, t1], may be shorter. A small
  // tolerance: frame times are sums of steps of dt.
  const double tol = 1e-9 * window_;
  const auto count = static_cast<std::size_t>(std::max(1.0, std::ceil((t_last - t_first) / window_ - 1e-9)));
  if (count > 100000) fail("--series", "the window is too short for this run: more than 1e5 windows");
  for (std::size_t k = count; k-- > 0;) {
    const double t1 = t_last - static_cast<double>(k) * window_, t0 = std::max(t1 - window_, t_first);
    ClassifyOptions o = options_;
    o.from_time = k + 1 == count ? t0 - tol : t0 + tol;
    o.until_time = t1 + tol;
    RunClassifier run(o);
    try {
      run.compute(path);
    } catch (const Error&) {
      continue;  // a window without frames (a gap in the output)
    }
    LabelWindow w;
    w.t0 = t0;
    w.t1 = t1;
    w.first_step = run.frame_steps().front();
    w.last_step = run.frame_steps().back();
    w.frames = run.frame_steps().size();
    w.phase = run.classifier().phase();
    w.margin = run.classifier().margin();
    w.nearest = run.classifier().nearest().quantity;
    w.evidence = run.evidence().evidence();
    windows_.push_back(std::move(w));
  }
}

std::string LabelSeries::csv() const {
  std::string out =
      "t_start_s,t_end_s,first_step,last_step,frames,label,margin,nearest,gas_phi,free_fraction,"
      "largest_aggregate,dense_fraction,z_dense,phi_pmax,crystalline_fraction,q6_sharpness,"
      "largest_solid_cluster,x_amplitude\n";
  char buf[512];
  for (const LabelWindow& w : windows_) {
    const Evidence& e = w.evidence;
    std::snprintf(
        buf, sizeof buf, "%.6g,%.6g,%lld,%lld,%zu,%s,%.4f,%s,%.5g,%.5g,%.5g,%.5g,%.5g,%.5g,%.5g,%.5g,%.5g,%.5g\n", w.t0,
        w.t1, static_cast<long long>(w.first_step), static_cast<long long>(w.last_step), w.frames, to_string(w.phase),
        w.margin, w.nearest.c_str(), e.gas_phi, e.free_fraction, e.largest_aggregate, e.dense_fraction, e.z_dense,
        e.phi_pmax, e.crystalline_fraction, e.q6_sharpness, e.largest_solid_cluster, e.x_amplitude);
    out += buf;
  }
  return out;
}

}  // namespace granvdw
