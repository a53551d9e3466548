#include "observables_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "granvdw/error.hpp"
#include "granvdw/version.hpp"
#include "io/json_writer.hpp"
#include "io/results_file.hpp"
#include "io/table.hpp"

namespace granvdw {
namespace {

// Energies the simulator records at its thermo interval (docs/model.md section
// 5); copied over the selected frames' step range when the input has them.
constexpr const char* kThermo[] = {"kinetic_energy", "elastic_energy", "vdw_energy",
                                   "total_energy",   "wall_work",      "dissipated_energy"};

const char* const kRdfDescription =
    "pairs per bin over the ideal-gas expectation in the accessible slab of thickness "
    "(zhi - zlo) - d, minimum image in x and y, no images across z; the shell fraction "
    "inside the slab, 1 - r / (2 H), is part of the expectation, so an ideal gas gives 1";

std::vector<double> edges(const Histogram& h) {
  std::vector<double> e(h.nbins() + 1);
  for (std::size_t b = 0; b <= h.nbins(); ++b) e[b] = h.lo() + static_cast<double>(b) * h.bin_width();
  return e;
}

std::vector<std::int64_t> as_int64(const std::vector<std::uint64_t>& v) { return {v.begin(), v.end()}; }

double nan_if_empty(const std::optional<double>& v) { return v.value_or(std::numeric_limits<double>::quiet_NaN()); }

io::Table profile_table(const DensityProfile& p) {
  io::Table t;
  const std::string along = p.axis() == ProfileAxis::x ? "x in [0, lx)" : "z - zlo in [0, zhi - zlo]";
  t.add("position", "m", "bin centre, " + along).values = p.position();
  t.add("number_density", "m-3", "frame mean of the number density").values = p.number_density();
  t.add("filling_fraction", "1", "frame mean of n (pi/6) d^3").values = p.filling_fraction();
  auto& counts = t.add("counts", "1", "centres in the bin, summed over frames", true).values;
  counts.assign(p.counts().begin(), p.counts().end());
  return t;
}

io::Table modes_table(const DensityProfile& p) {
  io::Table t;
  const std::vector<double> a = p.amplitudes();
  auto& k = t.add("k", "1", "Fourier mode (wave number 2 pi k / length)", true).values;
  for (std::size_t m = 0; m < a.size(); ++m) k.push_back(static_cast<double>(m));
  t.add("amplitude", "1", "frame mean of |c_k| / c_0 of the bin counts").values = a;
  return t;
}

io::Table rdf_table(const RadialDistribution& rdf) {
  io::Table t;
  t.add("r", "m", "bin centre").values = rdf.r();
  t.add("g", "1", kRdfDescription).values = rdf.g();
  auto& pairs = t.add("pairs", "1", "pairs in the bin over all frames (sigma_g = g / sqrt(pairs))", true).values;
  pairs.assign(rdf.pair_counts().begin(), rdf.pair_counts().end());
  return t;
}

io::Table distribution_table(const Distribution& d) {
  io::Table t;
  const Histogram& h = d.histogram;
  const std::vector<double> e = edges(h);
  t.add("lo", d.unit, "lower bin edge").values.assign(e.begin(), e.end() - 1);
  t.add("hi", d.unit, "upper bin edge").values.assign(e.begin() + 1, e.end());
  t.add("center", d.unit, "bin centre").values = h.centers();
  auto& c = t.add("count", "1", "values in the bin over all frames", true).values;
  c.assign(h.counts().bins.begin(), h.counts().bins.end());
  t.add("density", "1", "probability density over all frames (integrates to 1 over the range)").values = h.density();
  return t;
}

void write_profile(io::ResultsFile& out, const std::string& group, const DensityProfile& p) {
  out.write(group, profile_table(p));
  const io::Table modes = modes_table(p);
  out.write(group + "/amplitude", std::span<const double>(modes["amplitude"].values), "1",
            modes["amplitude"].description);
  out.attribute(group, "dominant_mode", static_cast<std::int64_t>(p.dominant_mode()));
  out.attribute(group, "frames", static_cast<std::int64_t>(p.frames()));
}

}  // namespace

void write_observables_hdf5(const std::string& path, const TrajectoryInput& input, const TrajectoryObservables& obs) {
  io::ResultsFile out(path);
  // Lengths without a unit in the trajectory are not metres: no SI labels then.
  if (input.reader().reduced_units()) out.use_reduced_units();
  const AnalysisSettings& s = input.settings();
  out.attribute("/", "creator", std::string("granvdw-analyze ") + kVersion);
  out.attribute("/", "source", input.path());
  out.attribute("/", "n_particles", static_cast<std::int64_t>(input.reader().n_particles()));
  out.attribute("/", "diameter", input.diameter());
  out.attribute("/", "r_c", s.rc * input.diameter());
  out.attribute("/", "d_c", s.d_c);
  out.attribute("/", "xi_min", static_cast<std::int64_t>(s.xi_min));

  out.write("frames", obs.axes());
  out.write("frames", obs.series());

  for (const Distribution& d : obs.distributions()) {
    const std::string g = "distributions/" + d.name;
    const Histogram& h = d.histogram;
    const std::vector<double> e = edges(h);
    out.write(g + "/edges", std::span<const double>(e), d.unit, "bin edges of " + d.description);
    out.write(g + "/centers", std::span<const double>(h.centers()), d.unit, "bin centres");
    std::vector<std::int64_t> counts, under, over;
    for (const BinCounts& f : d.frames) {
      counts.insert(counts.end(), f.bins.begin(), f.bins.end());
      under.push_back(static_cast<std::int64_t>(f.underflow));
      over.push_back(static_cast<std::int64_t>(f.overflow));
    }
    out.write(g + "/counts", std::span<const std::int64_t>(counts), "1", "counts per frame and bin",
              {d.frames.size(), h.nbins()});
    out.write(g + "/underflow", std::span<const std::int64_t>(under), "1", "values below the range, per frame");
    out.write(g + "/overflow", std::span<const std::int64_t>(over), "1", "values at or above the range, per frame");
    out.write(g + "/total", std::span<const std::int64_t>(as_int64(h.counts().bins)), "1",
              "counts per bin over all frames");
    out.write(g + "/density", std::span<const double>(h.density()), "1",
              "probability density over all frames (integrates to 1 over the range)");
    out.attribute(g, "description", d.description);
  }
  out.write_scalar("distributions/phi_loc/phi_pmax", nan_if_empty(obs.phi_pmax()), "1",
                   "peak of the dense mode (phi_loc >= 0.3, the classifier's phi_dense) over all frames; NaN if none");

  out.write("rdf", rdf_table(obs.rdf()));
  out.attribute("rdf", "frames", static_cast<std::int64_t>(obs.rdf().frames()));
  write_profile(out, "profiles/x", obs.profile_x());
  write_profile(out, "profiles/z", obs.profile_z());

  const std::vector<double>& step = obs.axes()["step"].values;
  const auto [lo, hi] = std::minmax_element(step.begin(), step.end());
  for (const char* name : kThermo) {
    if (!input.reader().has_series(name)) continue;
    const Series s = input.reader().series(name);
    if (s.width != 1) continue;
    std::vector<std::int64_t> st;
    std::vector<double> t, v;
    for (std::size_t r = 0; r < s.step.size(); ++r)
      if (s.step[r] >= *lo && s.step[r] <= *hi) {
        st.push_back(s.step[r]);
        t.push_back(s.time[r]);
        v.push_back(s.value[r]);
      }
    const std::string g = std::string("thermo/") + name;
    out.write(g + "/step", std::span<const std::int64_t>(st), "1", "simulation step");
    out.write(g + "/time", std::span<const double>(t), "s", "time");
    out.write(g + "/value", std::span<const double>(v), "J", std::string(name) + " from the input's /observables");
  }
  out.close();
}

void write_observables_csv(const std::string& directory, const TrajectoryObservables& obs) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) fail(directory, "cannot create directory: " + ec.message());
  const auto file = [&](const std::string& name) { return (std::filesystem::path(directory) / name).string(); };

  io::write_csv(file("frames.csv"), {&obs.axes(), &obs.series()});
  for (const Distribution& d : obs.distributions()) {
    const io::Table t = distribution_table(d);
    io::write_csv(file("distribution_" + d.name + ".csv"), {&t});
    // Long form, one row per frame and bin: easy to pivot in pandas.
    io::Table f;
    auto& frame = f.add("frame", "1", "", true).values;
    auto& lo = f.add("lo", d.unit, "").values;
    auto& hi = f.add("hi", d.unit, "").values;
    auto& count = f.add("count", "1", "", true).values;
    const std::vector<double>& frames = obs.axes()["frame"].values;
    const std::vector<double> e = edges(d.histogram);
    for (std::size_t k = 0; k < d.frames.size(); ++k)
      for (std::size_t b = 0; b < d.histogram.nbins(); ++b) {
        frame.push_back(frames[k]);
        lo.push_back(e[b]);
        hi.push_back(e[b + 1]);
        count.push_back(static_cast<double>(d.frames[k].bins[b]));
      }
    io::write_csv(file("distribution_" + d.name + "_frames.csv"), {&f});
  }
  const io::Table rdf = rdf_table(obs.rdf());
  io::write_csv(file("rdf.csv"), {&rdf});
  for (const auto& [axis, p] : {std::pair{"x", &obs.profile_x()}, std::pair{"z", &obs.profile_z()}}) {
    const io::Table t = profile_table(*p), m = modes_table(*p);
    io::write_csv(file(std::string("profile_") + axis + ".csv"), {&t});
    io::write_csv(file(std::string("modes_") + axis + ".csv"), {&m});
  }
}

std::string observables_json(const TrajectoryInput& input, const TrajectoryObservables& obs) {
  io::JsonWriter j;
  j.begin_object();
  j.key("source");
  j.value(std::string_view(input.path()));
  j.key("n_particles");
  j.value(static_cast<std::int64_t>(input.reader().n_particles()));
  j.key("diameter");
  j.value(input.diameter());
  j.key("frames");
  j.begin_array(true);
  for (double f : obs.axes()["frame"].values) j.value(static_cast<std::int64_t>(f));
  j.end_array();
  j.key("step_range");
  j.begin_array(true);
  j.value(static_cast<std::int64_t>(obs.axes()["step"].values.front()));
  j.value(static_cast<std::int64_t>(obs.axes()["step"].values.back()));
  j.end_array();

  // NaN entries (phi_pmax of a frame without dense cells) are left out of a mean.
  j.key("mean");
  j.begin_object();
  for (const io::Column& c : obs.series().columns()) {
    double sum = 0;
    std::size_t count = 0;
    for (double v : c.values)
      if (!std::isnan(v)) {
        sum += v;
        ++count;
      }
    j.key(c.name);
    j.value(count ? sum / static_cast<double>(count) : std::numeric_limits<double>::quiet_NaN());
  }
  j.end_object();

  j.key("phi_pmax");
  j.value(nan_if_empty(obs.phi_pmax()));
  for (const auto& [name, p] : {std::pair{"x", &obs.profile_x()}, std::pair{"z", &obs.profile_z()}}) {
    const std::vector<double> a = p->amplitudes();
    j.key(std::string("profile_") + name);
    j.begin_object();
    j.key("dominant_mode");
    j.value(static_cast<std::int64_t>(p->dominant_mode()));
    j.key("dominant_amplitude");
    j.value(a[p->dominant_mode()]);
    j.key("mode1_amplitude");
    j.value(a[1]);
    j.end_object();
  }
  j.key("largest_cluster_max");
  const auto& largest = obs.series()["largest_cluster"].values;
  j.value(static_cast<std::int64_t>(*std::max_element(largest.begin(), largest.end())));
  j.end_object();
  return j.str() + "\n";
}

}  // namespace granvdw
