// Trajectories and runs: granvdw.open (the reader every granvdw-analyze
// command starts from, cli/trajectory_input.hpp) and granvdw.classify (the
// classify command's RunClassifier and its JSON report).
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "classify_cli.hpp"
#include "classify_report.hpp"
#include "granvdw/error.hpp"
#include "granvdw/log.hpp"
#include "phase/run_classifier.hpp"
#include "trajectory_input.hpp"

namespace granvdw::python {

void issue_warnings() {
  const py::object warn = py::module_::import("warnings").attr("warn");
  for (const std::string& w : log::take_warnings()) warn(w, py::module_::import("builtins").attr("UserWarning"), 1);
}

namespace {

std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// A length as --diameter takes it: metres (a number) or text with a unit.
std::string length_text(const py::object& value) {
  if (value.is_none()) return "";
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  return shortest(value.cast<double>());
}

class Trajectory {
 public:
  Trajectory(const std::string& path, const py::object& diameter, const std::string& group, const py::object& walls,
             const std::optional<std::string>& length_unit)
      : input_(options(path, diameter, group, walls, length_unit)) {}

  std::size_t size() const { return input_.reader().n_frames(); }
  const TrajectoryInput& input() const { return input_; }

  std::size_t index(py::ssize_t i) const {
    const auto n = static_cast<py::ssize_t>(size());
    const py::ssize_t k = i < 0 ? i + n : i;
    if (k < 0 || k >= n)
      throw py::index_error("frame " + std::to_string(i) + " out of range (" + std::to_string(n) + " frames)");
    return static_cast<std::size_t>(k);
  }

  py::array_t<double> positions(py::ssize_t i) const {
    std::vector<double> x, y, z;
    input_.reader().positions(index(i), x, y, z);
    return interleave(x, y, z);
  }
  // traj[a:b:c]: the frames of the slice as one (k, N, 3) array, the CLI's --frames a:b:c.
  py::array_t<double> positions_of(const py::slice& slice) const {
    std::size_t start = 0, stop = 0, step = 0, count = 0;
    if (!slice.compute(size(), &start, &stop, &step, &count)) throw py::error_already_set();
    const auto n = static_cast<py::ssize_t>(input_.reader().n_particles());
    py::array_t<double> out({static_cast<py::ssize_t>(count), n, py::ssize_t{3}});
    double* p = out.mutable_data();
    for (std::size_t k = 0; k < count; ++k) {
      const py::array_t<double> frame = positions(static_cast<py::ssize_t>(start + k * step));
      std::copy(frame.data(), frame.data() + 3 * n, p + k * 3 * n);
    }
    return out;
  }
  py::array_t<double> velocities(py::ssize_t i) const {
    if (!input_.reader().has_velocities()) fail(input_.path(), "the file stores no velocities");
    std::vector<double> x, y, z;
    input_.reader().velocities(index(i), x, y, z);
    return interleave(x, y, z);
  }

 private:
  static InputOptions options(const std::string& path, const py::object& diameter, const std::string& group,
                              const py::object& walls, const std::optional<std::string>& length_unit) {
    InputOptions o;
    o.path = path;
    o.frames = ":";
    o.diameter = length_text(diameter);
    o.group = group;
    if (!walls.is_none()) {  // as --walls takes them
      const auto w = walls.cast<std::pair<double, double>>();
      o.walls = shortest(w.first) + "," + shortest(w.second);
      parse_walls(o.walls, "walls");
    }
    if (length_unit) o.length_unit = *length_unit;
    o.quiet = true;
    return o;
  }
  static py::array_t<double> interleave(const std::vector<double>& x, const std::vector<double>& y,
                                        const std::vector<double>& z) {
    py::array_t<double> out({static_cast<py::ssize_t>(x.size()), py::ssize_t{3}});
    double* p = out.mutable_data();
    for (std::size_t i = 0; i < x.size(); ++i) {
      p[3 * i] = x[i];
      p[3 * i + 1] = y[i];
      p[3 * i + 2] = z[i];
    }
    return out;
  }

  TrajectoryInput input_;
};

py::object classify(const std::filesystem::path& file, std::size_t last, std::optional<std::int64_t> spacing,
                    double spacing_time, std::size_t min_frames, std::optional<std::int64_t> from_step,
                    const py::object& start, const py::object& until, const py::object& diameter, double rc, double dc,
                    int xi_min, const std::optional<std::string>& thresholds_file,
                    const std::optional<std::map<std::string, double>>& thresholds, const std::string& protocol,
                    double start_amplitude, bool strict, std::optional<int> threads) {
  const std::string path = file.string();
  // The classify command's options, resolved by its own code (classify_cli.hpp).
  ClassifyCli cli;
  cli.options.last = last;
  if (spacing) cli.spacing = *spacing;
  cli.options.spacing_time = spacing_time;
  cli.options.min_frames = min_frames;
  cli.options.analysis = AnalysisSettings{rc, dc, xi_min};
  if (from_step) cli.from_step = *from_step;
  // --from / --until: a step count (an int) or a time in seconds ("40s").
  const auto bound = [](const py::object& v) { return v.is_none() ? std::string() : py::str(v).cast<std::string>(); };
  cli.from = bound(start);
  cli.until = bound(until);
  cli.diameter = length_text(diameter);
  if (thresholds_file) cli.thresholds_file = *thresholds_file;
  if (thresholds)
    for (const auto& [name, value] : *thresholds) cli.thresholds.push_back(name + "=" + shortest(value));
  if (last < 1) fail("last", "must be positive");
  if (min_frames < 1) fail("min_frames", "must be positive");
  if (spacing && *spacing < 0) fail("spacing", "must not be negative");
  if (!(spacing_time >= 0)) fail("spacing_time", "must not be negative");
  const ClassifyOptions options = resolve(cli);
  ThreadScope scope(threads);
  RunClassifier run(options);
  run.compute(path);
  if (strict && run.steadiness().checked && !run.steadiness().steady)
    fail(path, "not steady (--strict): " + run.steadiness().drifting.front());
  if (strict && run.classifier().phase() == Phase::undecided)
    fail(path, "undecided (--strict): " + run.classifier().remarks().front());
  const std::string report = classify_json_report(run, protocol, start_amplitude, options.thresholds);
  for (const std::string& w : run.warnings()) log::warn(path + ": " + w);
  issue_warnings();
  return py::module_::import("json").attr("loads")(report);
}

}  // namespace

namespace {

void bind_trajectory_class(py::module_& m) {
  py::class_<Trajectory>(m, "Trajectory", R"(A trajectory (H5MD or LAMMPS dump), read as granvdw-analyze reads it.

Made by granvdw.open(path). len() is the number of complete frames;
traj[i] (negative i counts from the end; iteration works) is the (N, 3)
float64 positions of frame i in metres, x and y wrapped into the box;
traj[a:b:c] those of a slice of frames as one (k, N, 3) array.)")
      .def("__len__", &Trajectory::size)
      .def("__getitem__", &Trajectory::positions, py::arg("i"))
      .def("__getitem__", &Trajectory::positions_of, py::arg("frames"))
      .def("positions", &Trajectory::positions, py::arg("i"), "(N, 3) positions of frame i (m)")
      .def("velocities", &Trajectory::velocities, py::arg("i"), "(N, 3) velocities of frame i (m/s)")
      .def(
          "box", [](const Trajectory& t, py::ssize_t i) { return t.input().reader().box(t.index(i)); }, py::arg("i"),
          "granvdw.Box of frame i (the walls at that frame, m)")
      .def(
          "walls",
          [](const Trajectory& t, py::ssize_t i) {
            const Box b = t.input().reader().box(t.index(i));
            return py::make_tuple(b.zlo, b.zhi);
          },
          py::arg("i"), "(z_lo, z_hi) of frame i (m)")
      .def_property_readonly(
          "steps",
          [](const Trajectory& t) {
            py::array_t<std::int64_t> a(static_cast<py::ssize_t>(t.size()));
            for (std::size_t i = 0; i < t.size(); ++i) a.mutable_data()[i] = t.input().reader().step(i);
            return a;
          },
          "simulation step of each frame")
      .def_property_readonly(
          "times",
          [](const Trajectory& t) {
            py::array_t<double> a(static_cast<py::ssize_t>(t.size()));
            for (std::size_t i = 0; i < t.size(); ++i) a.mutable_data()[i] = t.input().reader().time(i);
            return a;
          },
          "time of each frame (s)")
      .def_property_readonly(
          "diameter", [](const Trajectory& t) { return t.input().diameter(); },
          "particle diameter (m): the file's, or the one given to open()")
      .def_property_readonly("n_particles", [](const Trajectory& t) { return t.input().reader().n_particles(); })
      .def_property_readonly("path", [](const Trajectory& t) { return t.input().path(); })
      .def_property_readonly("has_velocities", [](const Trajectory& t) { return t.input().reader().has_velocities(); })
      .def_property_readonly(
          "warnings", [](const Trajectory& t) { return t.input().reader().warnings(); },
          "what the reader noticed (e.g. a truncated last frame it dropped)")
      .def_property_readonly(
          "config", [](const Trajectory& t) { return t.input().reader().config_text(); },
          "the run's TOML configuration as stored in the file, or None")
      .def("__repr__", [](const Trajectory& t) {
        return "<granvdw.Trajectory " + t.input().path() + ": " + std::to_string(t.size()) + " frames of " +
               std::to_string(t.input().reader().n_particles()) + " particles>";
      });
}

void bind_open(py::module_& m) {
  m.def(
      "open",
      [](const std::filesystem::path& path, const py::object& diameter, const std::string& group,
         const py::object& walls, const std::optional<std::string>& length_unit) {
        auto t = std::make_unique<Trajectory>(path.string(), diameter, group, walls, length_unit);
        issue_warnings();  // the reader's, which TrajectoryInput reported
        return t;
      },
      py::arg("path"), py::kw_only(), py::arg("diameter") = py::none(), py::arg("group") = "",
      py::arg("walls") = py::none(), py::arg("length_unit") = py::none(),
      R"(Open a trajectory as the CLI does: H5MD (granvdw-sim's or any H5MD 1.1
file) or a LAMMPS text dump (dump custom / dump atom, plain or gzip), told
apart by content. Frames come in metres, sorted by id for a dump.

diameter     the CLI's --diameter: metres (float) or text with a unit
             ("70um"); needed when the file stores none, and the length
             unit of a file in reduced units (LAMMPS units lj).
group        --group: the H5MD particles group (default: the only one).
walls        --walls: (z_lo, z_hi) in the file's length unit, instead of
             the box bounds in z.
length_unit  --length-unit: a dump's length unit ("m", "um") or LAMMPS
             units style ("si", "micro"); default its ITEM: UNITS.
Raises granvdw.Error naming the file (and frame and line of a dump).)");
}

void bind_classify(py::module_& m) {
  m.def("classify", &classify, py::arg("path"), py::kw_only(), py::arg("last") = 20, py::arg("spacing") = py::none(),
        py::arg("spacing_time") = 1.0, py::arg("min_frames") = 3, py::arg("from_step") = py::none(),
        py::arg("start") = py::none(), py::arg("until") = py::none(), py::arg("diameter") = py::none(),
        py::arg("rc") = 1.01, py::arg("dc") = 0.8, py::arg("xi_min") = 6, py::arg("thresholds_file") = py::none(),
        py::arg("thresholds") = py::none(), py::arg("protocol") = "", py::arg("start_amplitude") = NAN,
        py::arg("strict") = false, py::arg("threads") = py::none(),
        R"(Phase label of a run, as `granvdw-analyze classify --json` gives it.

Returns the JSON report as a dict: "label", "margin", "nearest" (the
criterion closest to its threshold), "evidence", "decisions",
"parameters", "steady", "frame_steps", "thresholds", "warnings"
(docs/phases.md). The keywords are the CLI's options: last (--last),
spacing, spacing_time (--spacing-time), min_frames, from_step, start
(--from) and until (--until): a step count or a time with an s ("40s"), diameter, rc, dc, xi_min,
thresholds_file (--thresholds), thresholds (a dict, --threshold
name=value each), protocol, start_amplitude, strict, threads.
Raises granvdw.Error naming the file for unreadable input.)");
}

}  // namespace

void bind_trajectory(py::module_& m) {
  bind_trajectory_class(m);
  bind_open(m);
  bind_classify(m);
}

}  // namespace granvdw::python
