// The module itself, its error class, threads, Box and FrameAnalysis: the
// per-frame analysis of granvdw-analyze (analysis/pipeline.hpp) and the
// per-frame observables of its observables command (trajectory_observables.hpp).
#include <omp.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "bindings.hpp"
#include "frame.hpp"
#include "granvdw/box.hpp"
#include "granvdw/error.hpp"
#include "granvdw/log.hpp"
#include "granvdw/thread_limit.hpp"
#include "granvdw/version.hpp"
#include "particle_fields.hpp"
#include "pipeline.hpp"
#include "trajectory_observables.hpp"

namespace granvdw::python {

ThreadScope::ThreadScope(std::optional<int> threads) : previous_(omp_get_max_threads()) {
  if (!threads) return;
  if (*threads < 1 || *threads > max_threads())
    fail("threads", "must be 1 to " + std::to_string(max_threads()) + ", not " + std::to_string(*threads));
  omp_set_num_threads(*threads);
}
ThreadScope::~ThreadScope() { omp_set_num_threads(previous_); }

namespace {

Box make_box(double lx, double ly, std::pair<double, double> walls) {
  if (!(lx > 0) || !(ly > 0) || !std::isfinite(lx) || !std::isfinite(ly))
    fail("Box", "the periodic edges lx, ly must be positive and finite");
  if (!(walls.second > walls.first) || !std::isfinite(walls.first) || !std::isfinite(walls.second))
    fail("Box", "the walls (z_lo, z_hi) need z_lo < z_hi, both finite");
  return Box{lx, ly, walls.first, walls.second};
}

// One frame as the analysis takes it; x and y are wrapped into the periodic
// box as the H5MD reader does (positions it returned stay untouched).
Frame make_frame(const py::array_t<double, py::array::c_style | py::array::forcecast>& positions, const Box& box,
                 double diameter) {
  if (positions.ndim() != 2 || positions.shape(1) != 3) {
    std::string shape;
    for (py::ssize_t k = 0; k < positions.ndim(); ++k) shape += (k ? ", " : "") + std::to_string(positions.shape(k));
    fail("positions", "expected an (N, 3) array, got shape (" + shape + ")");
  }
  Frame f;
  f.box = box;
  f.diameter = diameter;
  const auto n = static_cast<std::size_t>(positions.shape(0));
  f.x.resize(n);
  f.y.resize(n);
  f.z.resize(n);
  const double* p = positions.data();
  for (std::size_t i = 0; i < n; ++i) {
    double x = p[3 * i], y = p[3 * i + 1];
    const double z = p[3 * i + 2];
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      fail("positions", "particle " + std::to_string(i) + " has a non-finite coordinate");
    if (x < 0 || x > box.lx) x = Box::wrap(x, box.lx);
    if (y < 0 || y > box.ly) y = Box::wrap(y, box.ly);
    f.x[i] = x;
    f.y[i] = y;
    f.z[i] = z;
  }
  return f;
}

// FrameAnalysis with the frame it last computed and, on first request, the
// per-frame observables of that frame.
class PyFrameAnalysis {
 public:
  PyFrameAnalysis(const Box& box, double diameter, double rc, double dc, int xi_min)
      : box_(box), diameter_(diameter), analysis_(AnalysisSettings{rc, dc, xi_min}) {
    if (!(diameter > 0) || !std::isfinite(diameter)) fail("FrameAnalysis", "the diameter must be positive");
  }

  void compute(const py::array_t<double, py::array::c_style | py::array::forcecast>& positions,
               const std::optional<Box>& box, std::optional<int> threads) {
    if (box) box_ = *box;
    Frame frame = make_frame(positions, box_, diameter_);
    computed_ = false;
    observables_.reset();
    {
      ThreadScope scope(threads);
      py::gil_scoped_release release;
      analysis_.compute(frame);
    }
    frame_ = std::move(frame);
    computed_ = true;
  }

  bool computed() const { return computed_; }
  const FrameAnalysis& analysis() const {
    if (!computed_) fail("FrameAnalysis", "no frame computed yet: call compute(positions) first");
    return analysis_;
  }
  const Frame& frame() const {
    analysis();
    return frame_;
  }
  // Under the GIL: FFTW's planner is not thread-safe.
  const TrajectoryObservables& observables() {
    if (!observables_) {
      auto o = std::make_unique<TrajectoryObservables>(ObservableSettings{}, frame());
      o->add(0, frame_, analysis_);
      observables_ = std::move(o);
    }
    return *observables_;
  }
  const Box& box() const { return box_; }
  double diameter() const { return diameter_; }
  const AnalysisSettings& settings() const { return analysis_.settings(); }

 private:
  Box box_;
  double diameter_;
  FrameAnalysis analysis_;
  Frame frame_;
  bool computed_ = false;
  std::unique_ptr<TrajectoryObservables> observables_;
};

py::dict profile_dict(const DensityProfile& p) {
  py::dict d;
  d["position"] = to_numpy(p.position());
  d["filling_fraction"] = to_numpy(p.filling_fraction());
  d["number_density"] = to_numpy(p.number_density());
  d["counts"] = to_numpy(p.counts());
  d["amplitudes"] = to_numpy(p.amplitudes());
  d["dominant_mode"] = p.dominant_mode();
  return d;
}

// A particle field of particle_fields.hpp (the CLI's column), as a numpy array.
py::array field_array(PyFrameAnalysis& self, const std::string& name) {
  const FrameAnalysis& a = self.analysis();
  const Frame& f = self.frame();
  for (const ParticleField& field : particle_fields()) {
    if (name != field.name) continue;
    const std::size_t n = a.size();
    if (field.integer) {
      py::array_t<int> out(static_cast<py::ssize_t>(n));
      for (std::size_t i = 0; i < n; ++i) out.mutable_data()[i] = static_cast<int>(field.value(f, a, i));
      return out;
    }
    py::array_t<double> out(static_cast<py::ssize_t>(n));
    for (std::size_t i = 0; i < n; ++i) out.mutable_data()[i] = field.value(f, a, i);
    return out;
  }
  fail("FrameAnalysis", "no particle field " + name);
}

constexpr const char* kFrameAnalysisDoc = R"(Per-particle structure of one frame, as granvdw-analyze computes it.

FrameAnalysis(box, diameter, rc=1.01, dc=0.8, xi_min=6)

box       granvdw.Box of the frames (compute() may pass another one)
diameter  particle diameter d, in the length unit of box and positions
rc        neighbour cut-off r_c / d: i and j are neighbours when |r_ij| < r_c d
dc        connection threshold d_c on d_6(i, j)
xi_min    a particle is solid-like when xi >= xi_min

After compute(positions) the per-particle arrays are (freud style,
properties returning numpy copies):

Z        coordination number N_b(i): neighbours closer than r_c d
q4, q6   Steinhardt bond order (Steinhardt, Nelson & Ronchetti 1983,
         Phys. Rev. B 28, 784): q_lm(i) = (1/N_b) sum_j Y_lm(r_ij),
         q_l(i) = sqrt(4 pi / (2l+1) sum_m |q_lm(i)|^2)
w4, w6   w_l hat(i) = sum_{m1+m2+m3=0} (l l l; m1 m2 m3) q_lm1 q_lm2 q_lm3
         / (sum_m |q_lm|^2)^(3/2)  (0 where q_l < 1e-12)
q4bar, q6bar  Lechner & Dellago 2008, J. Chem. Phys. 129, 114707:
         qbar_lm(i) = (1/(N_b+1)) sum_{k in {i} + neighbours} q_lm(k),
         qbar_l = sqrt(4 pi / (2l+1) sum_m |qbar_lm|^2)
xi       connection number (ten Wolde, Ruiz-Montero & Frenkel 1995,
         Phys. Rev. Lett. 75, 2714; 1996, J. Chem. Phys. 104, 9932):
         bonds with d_6(i,j) = Re sum_m q_6m(i) q_6m(j)* / (|q_6(i)| |q_6(j)|) > d_c
solid    1 where xi >= xi_min, else 0
cluster  solid cluster id (0 the largest), -1 when not solid-like
volume   Voronoi cell volume (periodic in x, y; clipped by the walls)
phi_loc  local filling fraction (pi/6) d^3 / volume

Global values: Q4, Q6, W4, W6 (bond-weighted mean q_lm of all particles,
Q_lm = sum_i N_b(i) q_lm(i) / sum_i N_b(i)), and frame_values, the row of
granvdw-analyze observables for this frame (phi_pmax, solid_fraction,
Q6_solid, ...); rdf and profile_x / profile_z for this frame alone.
Integer fields are int32 arrays, the others float64. Bit-identical to the
CSV of `granvdw-analyze particles` for the same frame and settings.

compute() releases the GIL; use one FrameAnalysis per Python thread.)";

void bind_threads(py::module_& m) {
  m.def(
      "set_num_threads",
      [](int n) {
        if (n < 1 || n > max_threads())
          fail("set_num_threads", "must be 1 to " + std::to_string(max_threads()) + ", not " + std::to_string(n));
        omp_set_num_threads(n);
      },
      py::arg("n"), "OpenMP threads of later computations in this Python thread (the CLI's --threads).");
  m.def(
      "get_num_threads", [] { return omp_get_max_threads(); },
      "OpenMP threads a computation in this Python thread uses.");
}

void bind_box(py::module_& m) {
  py::class_<Box>(m, "Box", R"(The slab: periodic in x and y, walls at z_lo and z_hi.

Box(lx, ly, walls=(z_lo, z_hi)). granvdw's analysis knows only this
geometry (a vibrated bed between two plates); a box periodic in z is not
supported. Lengths in any unit, the same as positions and the diameter.)")
      .def(py::init(&make_box), py::arg("lx"), py::arg("ly"), py::kw_only(), py::arg("walls"))
      .def_readonly("lx", &Box::lx)
      .def_readonly("ly", &Box::ly)
      .def_readonly("z_lo", &Box::zlo)
      .def_readonly("z_hi", &Box::zhi)
      .def_property_readonly("walls", [](const Box& b) { return py::make_tuple(b.zlo, b.zhi); })
      .def_property_readonly("lz", &Box::lz, "z_hi - z_lo")
      .def_property_readonly("volume", &Box::volume, "lx ly (z_hi - z_lo)")
      .def("__eq__",
           [](const Box& a, const Box& b) { return a.lx == b.lx && a.ly == b.ly && a.zlo == b.zlo && a.zhi == b.zhi; })
      .def("__repr__", [](const Box& b) {
        return "granvdw.Box(" + std::string(py::repr(py::float_(b.lx))) + ", " +
               std::string(py::repr(py::float_(b.ly))) + ", walls=(" + std::string(py::repr(py::float_(b.zlo))) + ", " +
               std::string(py::repr(py::float_(b.zhi))) + "))";
      });
}

// The whole-frame results: positions, global order, clusters, the row of
// observables, g(r) and the profiles.
void bind_frame_results(py::class_<PyFrameAnalysis>& fa) {
  fa.def_property_readonly(
        "positions",
        [](PyFrameAnalysis& s) {
          const Frame& f = s.frame();
          py::array_t<double> out({static_cast<py::ssize_t>(f.size()), py::ssize_t{3}});
          double* p = out.mutable_data();
          for (std::size_t i = 0; i < f.size(); ++i) {
            p[3 * i] = f.x[i];
            p[3 * i + 1] = f.y[i];
            p[3 * i + 2] = f.z[i];
          }
          return out;
        },
        "the positions analysed, x and y wrapped")
      .def_property_readonly(
          "Q4", [](PyFrameAnalysis& s) { return s.analysis().order().Ql(4); }, "global Q_4")
      .def_property_readonly(
          "Q6", [](PyFrameAnalysis& s) { return s.analysis().order().Ql(6); }, "global Q_6")
      .def_property_readonly(
          "W4", [](PyFrameAnalysis& s) { return s.analysis().order().Wl(4); }, "global W_4 hat")
      .def_property_readonly(
          "W6", [](PyFrameAnalysis& s) { return s.analysis().order().Wl(6); }, "global W_6 hat")
      .def_property_readonly(
          "cluster_sizes",
          [](PyFrameAnalysis& s) { return to_numpy<std::size_t, std::int64_t>(s.analysis().clusters().sizes()); },
          "sizes of the solid clusters, largest first")
      .def_property_readonly(
          "frame_values",
          [](PyFrameAnalysis& s) {
            py::dict d;
            for (const io::Column& c : s.observables().series().columns()) {
              if (c.integer)
                d[c.name.c_str()] = static_cast<std::int64_t>(c.values.front());
              else
                d[c.name.c_str()] = c.values.front();
            }
            return d;
          },
          "this frame's row of `granvdw-analyze observables` (series.csv) as a dict")
      .def_property_readonly(
          "phi_pmax", [](PyFrameAnalysis& s) { return s.observables().series()["phi_pmax"].values.front(); },
          "dense-mode (phi_loc >= 0.3) peak of this frame's phi_loc histogram; NaN when empty")
      .def_property_readonly(
          "rdf",
          [](PyFrameAnalysis& s) {
            const RadialDistribution& r = s.observables().rdf();
            return py::make_tuple(to_numpy(r.r()), to_numpy(r.g()));
          },
          "(r, g): g(r) of this frame, the CLI's defaults (200 bins to 5 d, clipped to the box)")
      .def_property_readonly(
          "profile_x", [](PyFrameAnalysis& s) { return profile_dict(s.observables().profile_x()); },
          "density profile along x (bins of 1 d) of this frame, with its Fourier amplitudes")
      .def_property_readonly(
          "profile_z", [](PyFrameAnalysis& s) { return profile_dict(s.observables().profile_z()); },
          "density profile along z (bins of d/4) of this frame");
}

// FrameAnalysis: settings, compute(), one property per particle field, and
// the whole-frame results.
void bind_frame_analysis(py::module_& m) {
  auto fa =
      py::class_<PyFrameAnalysis>(m, "FrameAnalysis", kFrameAnalysisDoc)
          .def(py::init<const Box&, double, double, double, int>(), py::arg("box"), py::arg("diameter"),
               py::arg("rc") = 1.01, py::arg("dc") = 0.8, py::arg("xi_min") = 6)
          .def(
              "compute",
              [](py::object self, const py::array_t<double, py::array::c_style | py::array::forcecast>& positions,
                 std::optional<Box> box, std::optional<int> threads) {
                self.cast<PyFrameAnalysis&>().compute(positions, box, threads);
                return self;
              },
              py::arg("positions"), py::kw_only(), py::arg("box") = py::none(), py::arg("threads") = py::none(),
              R"(Analyse one frame; returns self.

positions  (N, 3) array, same length unit as box and diameter; x and y
           are wrapped into the periodic box
box        this frame's Box (walls move), replacing the one given so far
threads    OpenMP threads for this call (default: granvdw.get_num_threads())

Raises granvdw.Error for what the CLI refuses (a particle outside the
walls, coincident particles, ...).)")
          .def_property_readonly("box", &PyFrameAnalysis::box)
          .def_property_readonly("diameter", &PyFrameAnalysis::diameter)
          .def_property_readonly("rc", [](const PyFrameAnalysis& s) { return s.settings().rc; })
          .def_property_readonly("dc", [](const PyFrameAnalysis& s) { return s.settings().d_c; })
          .def_property_readonly("xi_min", [](const PyFrameAnalysis& s) { return s.settings().xi_min; })
          .def_property_readonly(
              "cutoff", [](const PyFrameAnalysis& s) { return s.analysis().cutoff(); }, "r_c d of the last frame")
          .def_property_readonly("N", [](const PyFrameAnalysis& s) { return s.analysis().size(); })
          .def("__repr__", [](const PyFrameAnalysis& s) {
            const std::string state = s.computed() ? std::to_string(s.analysis().size()) + " particles analysed"
                                                   : std::string("no frame computed yet");
            char buf[200];
            std::snprintf(buf, sizeof buf, "<granvdw.FrameAnalysis d = %g m, rc = %g d, dc = %g, xi_min = %d: %s>",
                          s.diameter(), s.settings().rc, s.settings().d_c, s.settings().xi_min, state.c_str());
            return std::string(buf);
          });
  for (const ParticleField& f : particle_fields()) {
    const std::string name = f.name;
    if (name == "x" || name == "y" || name == "z") continue;
    fa.def_property_readonly(
        f.name, [name](PyFrameAnalysis& s) { return field_array(s, name); },
        (std::string(f.description) + " [" + f.unit + "]").c_str());
  }
  bind_frame_results(fa);
}

}  // namespace

void bind_analysis(py::module_& m) {
  m.attr("__version__") = kVersion;
  auto& error = py::register_exception<Error>(m, "Error", PyExc_RuntimeError);
  error.doc() = "A granvdw input or analysis error; the message (the CLI's) names the file, key or frame at fault.";
  bind_threads(m);
  bind_box(m);
  bind_frame_analysis(m);
}

}  // namespace granvdw::python

PYBIND11_MODULE(_granvdw, m) {
  m.doc() = "granvdw: the analysis of granvdw-analyze as a Python module (docs/python.md)";
  // A notebook shows no stderr: warnings become Python warnings (bindings.hpp).
  granvdw::log::collect_warnings();
  granvdw::cap_environment_threads();
  granvdw::python::issue_warnings();
  granvdw::python::bind_analysis(m);
  granvdw::python::bind_trajectory(m);
}
