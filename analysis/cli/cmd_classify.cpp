// granvdw-analyze classify: the phase label of a run with its evidence and
// margin (docs/phases.md), as text, JSON, or a one-row phase-diagram CSV.
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <memory>
#include <string>
#include <utility>

#include "classify_cli.hpp"
#include "classify_report.hpp"
#include "commands.hpp"
#include "granvdw/error.hpp"
#include "granvdw/log.hpp"
#include "granvdw/output_file.hpp"
#include "io/json_writer.hpp"
#include "io/text_writer.hpp"
#include "phase/label_series.hpp"
#include "phase/phase_table.hpp"
#include "phase/run_classifier.hpp"

namespace granvdw {
namespace {

struct ClassifyCommand {
  std::string input, output, csv, protocol;
  ClassifyCli classify;
  double start_amplitude = NAN;
  double series = 0;  // s: a label series of windows this long instead of one label
  bool json = false, strict = false, quiet = false;
};

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

std::string criterion_text(const Criterion& c) {
  return c.quantity + " " + format("%.4g", c.value) + " " + c.relation + " " + c.threshold_name + " " +
         format("%.4g", c.threshold) + " (" + format("%+.3f", c.distance) + ")";
}

std::string text_report(const RunClassifier& run, const std::string& protocol) {
  const RunParameters& p = run.parameters();
  const Evidence e = run.evidence().evidence();
  const PhaseClassifier& c = run.classifier();
  const Steadiness& s = run.steadiness();
  std::string out;
  char buf[2048];
  std::snprintf(buf, sizeof buf, "%s: %s  (margin %.3f, nearest: %s %s %s)\n", run.path().c_str(), to_string(c.phase()),
                c.margin(), c.nearest().quantity.c_str(), c.nearest().relation.c_str(),
                c.nearest().threshold_name.c_str());
  out += buf;
  std::snprintf(buf, sizeof buf, "  run         A/d %g  phi %g  g %g m/s^2  seed %lld  %s  N %zu\n", p.amplitude_d,
                p.filling_fraction, p.gravity, static_cast<long long>(p.seed),
                (protocol.empty() ? p.init_mode : protocol).c_str(), e.particles);
  out += buf;
  std::snprintf(buf, sizeof buf,
                "  model       eps %g (%s mass: pair %.4f, wall %.4f)  H %g J  h0 %g m  U0 %.3g J  c %g\n",
                p.restitution, p.damping_mass.empty() ? "?" : p.damping_mass.c_str(), p.restitution_pair,
                p.restitution_wall, p.hamaker, p.h0, p.U0, p.shift_c);
  out += buf;
  if (!s.checked)
    out += "  steady      not checked (no energy series)\n";
  else
    out += std::string("  steady      ") + (s.steady ? "yes, from step " : "NO (transient cut at step ") +
           std::to_string(s.start_step) + (s.steady ? "\n" : ")\n");
  std::snprintf(buf, sizeof buf, "  frames      %zu, steps %lld to %lld, at least %lld apart\n",
                run.frame_steps().size(), static_cast<long long>(run.frame_steps().front()),
                static_cast<long long>(run.frame_steps().back()), static_cast<long long>(run.spacing()));
  out += buf;
  std::snprintf(
      buf, sizeof buf,
      "  evidence    gas (N_b = 0)         %.3f of all (q6 = 0 peak); beside the dense part %.3f, gas_phi %.4f\n"
      "              aggregate gas         %.3f  (aggregates < aggregate_min)\n"
      "              dense fraction        %.3f  (phi_loc >= phi_dense)\n"
      "              phi_pmax              %.3f dense mode, %.3f whole distribution\n"
      "              q6 peaks (dense)      hcp 0.485: %.3f of it, sharpness %.2f; fcc 0.575: %.3f, %.2f\n"
      "              Z (r_c)               dense %.2f (%.3f at Z >= z_crystal), all %.2f, aggr. gas %.2f\n"
      "              Z (g(r) minimum)      r_min %.2f d: mean %.2f, width %.2f, dense %.2f\n"
      "              g(r) second peak      %.3f (rise from g(r_min), less twice its error)\n"
      "              crystalline fraction  %.3f  of the dense part (fcc %.3f, hcp %.3f)\n"
      "              solid clusters        %.1f of >= 2, largest %.0f; of xi >= 12: %.1f, largest %.0f\n"
      "              x-profile amplitude   %.3f  (k = %d; a uniform gas gives %.3f)\n"
      "              plug centre           x amplitude %.2f d (%d swings), z %.2f d (%d swings)\n"
      "              largest aggregate     %.3f  of the particles\n"
      "              z-profile waves       rms %.3f, two-peak frames %.2f\n",
      e.isolated_fraction, e.free_fraction, e.gas_phi, e.gas_fraction, e.dense_fraction, e.phi_pmax, e.phi_pmax_all,
      e.q6_hcp.weight, e.q6_hcp.sharpness, e.q6_fcc.weight, e.q6_fcc.sharpness, e.z_dense, e.z12_fraction, e.z_mean,
      e.z_gas, e.shell.r_min, e.shell.z_mean, e.shell.z_width, e.shell.z_dense, e.shell.second_peak,
      e.crystalline_fraction, e.fcc_fraction, e.hcp_fraction, e.solid_clusters, e.largest_solid_cluster,
      e.xi12_clusters, e.largest_xi12_cluster, e.x_amplitude, e.x_mode, e.x_noise, e.plug.x.amplitude, e.plug.x.swings,
      e.plug.z.amplitude, e.plug.z.swings, e.largest_aggregate, e.wave_amplitude, e.two_peak_frames);
  out += buf;
  const char* lead = "  decisions   ";
  for (const Decision& d : c.decisions()) {
    out += std::string(lead) + (d.part ? "  part: " : "") + d.question + "? " + (d.answer() ? "yes" : "no") +
           (d.conjunction ? "" : " (either)") + "\n";
    for (const Criterion& k : d.criteria) out += "                " + criterion_text(k) + "\n";
    lead = "              ";
  }
  for (const std::string& w : run.warnings()) out += "  warning     " + w + "\n";
  return out;
}

void criterion_json(io::JsonWriter& j, const Criterion& c) {
  j.begin_object();
  j.key("quantity");
  j.value(std::string_view(c.quantity));
  j.key("relation");
  j.value(std::string_view(c.relation));
  j.key("threshold_name");
  j.value(std::string_view(c.threshold_name));
  j.key("value");
  j.value(c.value);
  j.key("threshold");
  j.value(c.threshold);
  j.key("distance");
  j.value(c.distance);
  j.end_object();
}

void real(io::JsonWriter& j, const char* key, double v) {
  j.key(key);
  j.value(v);
}

// Several numbers, in the order given.
void reals(io::JsonWriter& j, std::initializer_list<std::pair<const char*, double>> values) {
  for (const auto& [key, v] : values) real(j, key, v);
}

void text(io::JsonWriter& j, const char* key, const std::string& v) {
  j.key(key);
  j.value(std::string_view(v));
}

template <class Values>
void array(io::JsonWriter& j, const char* key, const Values& values) {
  j.key(key);
  j.begin_array(true);
  for (const auto v : values) j.value(v);
  j.end_array();
}

void parameters_json(io::JsonWriter& j, const RunParameters& p, const Evidence& e, const std::string& protocol,
                     double start_amplitude) {
  j.key("parameters");
  j.begin_object();
  reals(j, {{"A_d", p.amplitude_d},
            {"phi", p.filling_fraction},
            {"eps", p.restitution},
            {"eps_pair", p.restitution_pair},
            {"eps_wall", p.restitution_wall},
            {"hamaker", p.hamaker},
            {"h0", p.h0},
            {"U0", p.U0},
            {"shift_c", p.shift_c},
            {"g", p.gravity}});
  text(j, "damping_mass", p.damping_mass);
  j.key("seed");
  j.value(p.seed);
  text(j, "protocol", protocol.empty() ? p.init_mode : protocol);
  real(j, "start_A_d", start_amplitude);
  text(j, "vdw_model", p.vdw_model);
  j.key("particles");
  j.value(static_cast<std::int64_t>(e.particles));
  j.end_object();
}

void steady_json(io::JsonWriter& j, const Steadiness& s) {
  j.key("steady");
  j.begin_object();
  j.key("checked");
  j.value(s.checked);
  j.key("steady");
  j.value(s.steady);
  j.key("start_step");
  j.value(s.start_step);
  j.end_object();
}

void plug_json(io::JsonWriter& j, const Evidence& e, const PlugMotion& motion) {
  j.key("plug");
  j.begin_object();
  j.key("frames");
  j.value(static_cast<std::int64_t>(e.plug.frames));
  real(j, "concentration", e.plug.concentration);
  for (const auto& [axis, m] : {std::pair{"x", e.plug.x}, std::pair{"z", e.plug.z}}) {
    j.key(axis);
    j.begin_object();
    real(j, "amplitude", m.amplitude);
    j.key("swings");
    j.value(static_cast<std::int64_t>(m.swings));
    j.key("oscillates");
    j.value(m.oscillates);
    j.end_object();
  }
  array(j, "x_centre", motion.x_centre());
  array(j, "z_centre", motion.z_centre());
  j.end_object();
}

void evidence_json(io::JsonWriter& j, const Evidence& e, const PlugMotion& motion, const PhaseThresholds& t) {
  j.key("evidence");
  j.begin_object();
  reals(j, {{"isolated_fraction", e.isolated_fraction},
            {"gas_phi", e.gas_phi},
            {"free_fraction", e.free_fraction},
            {"gas_fraction", e.gas_fraction},
            {"dense_fraction", e.dense_fraction},
            {"phi_pmax", e.phi_pmax},
            {"phi_pmax_all", e.phi_pmax_all}});
  for (const Q6Peak* q : {&e.q6_hcp, &e.q6_fcc}) {
    j.key(q == &e.q6_hcp ? "q6_hcp" : "q6_fcc");
    j.begin_object();
    reals(j, {{"reference", q->reference}, {"weight", q->weight}, {"sharpness", q->sharpness}});
    j.key("sharp");
    j.value(q->weight >= t.q6_peak_weight_min && q->sharpness >= t.q6_sharp_min);
    j.end_object();
  }
  reals(j, {{"q6_sharpness", e.q6_sharpness},
            {"z_gas", e.z_gas},
            {"z_dense", e.z_dense},
            {"z_mean", e.z_mean},
            {"z12_fraction", e.z12_fraction},
            {"r_gmin", e.shell.r_min},
            {"g_min", e.shell.g_min},
            {"gr_second_peak", e.shell.second_peak},
            {"z_gmin_mean", e.shell.z_mean},
            {"z_gmin_width", e.shell.z_width},
            {"z_gmin_dense", e.shell.z_dense},
            {"z_shell_width", e.z_shell_width},
            {"crystalline_fraction", e.crystalline_fraction},
            {"fcc_fraction", e.fcc_fraction},
            {"hcp_fraction", e.hcp_fraction},
            {"solid_clusters", e.solid_clusters},
            {"largest_solid_cluster", e.largest_solid_cluster},
            {"xi12_clusters", e.xi12_clusters},
            {"largest_xi12_cluster", e.largest_xi12_cluster},
            {"largest_aggregate", e.largest_aggregate},
            {"x_amplitude", e.x_amplitude}});
  j.key("x_mode");
  j.value(static_cast<std::int64_t>(e.x_mode));
  reals(j, {{"x_noise", e.x_noise}, {"wave_amplitude", e.wave_amplitude}, {"two_peak_frames", e.two_peak_frames}});
  plug_json(j, e, motion);
  j.end_object();
}

void decisions_json(io::JsonWriter& j, const PhaseClassifier& c) {
  j.key("decisions");
  j.begin_array();
  for (const Decision& d : c.decisions()) {
    j.begin_object();
    text(j, "question", d.question);
    j.key("answer");
    j.value(d.answer());
    text(j, "combine", d.conjunction ? "all" : "any");
    j.key("part");
    j.value(d.part);
    real(j, "robustness", d.robustness);
    j.key("criteria");
    j.begin_array();
    for (const Criterion& k : d.criteria) criterion_json(j, k);
    j.end_array();
    j.end_object();
  }
  j.end_array();
}

}  // namespace

std::string classify_json_report(const RunClassifier& run, const std::string& protocol, double start_amplitude,
                                 const PhaseThresholds& t) {
  const Evidence e = run.evidence().evidence();
  const PhaseClassifier& c = run.classifier();
  io::JsonWriter j;
  j.begin_object();
  text(j, "file", run.path());
  text(j, "label", to_string(c.phase()));
  real(j, "margin", c.margin());
  j.key("nearest");
  criterion_json(j, c.nearest());
  parameters_json(j, run.parameters(), e, protocol, start_amplitude);
  steady_json(j, run.steadiness());
  array(j, "frame_steps", run.frame_steps());
  j.key("spacing");
  j.value(run.spacing());
  evidence_json(j, e, run.evidence().plug_motion(), t);
  decisions_json(j, c);
  j.key("thresholds");
  j.begin_object();
  for (const auto& [name, value] : threshold_values(t)) real(j, name.c_str(), value);
  j.end_object();
  j.key("warnings");
  j.begin_array();
  for (const std::string& w : run.warnings()) j.value(std::string_view(w));
  j.end_array();
  j.end_object();
  return j.str() + "\n";
}

namespace {

void emit(const std::string& text, const std::string& path) {
  if (path.empty()) {
    io::write_stdout(text);
    return;
  }
  io::TextWriter out(path, ',');
  out.line(text.substr(0, text.size() - 1));  // line() adds the final newline
  out.close();
}

void run_classify(const ClassifyCommand& o) {
  const ClassifyOptions options = resolve(o.classify);
  io::protect_input(o.input);
  for (const std::string& out : {o.output, o.csv})
    if (!out.empty()) io::refuse_input_as_output(out);
  if (o.series > 0) {
    if (o.json || !o.csv.empty()) fail("--series", "writes a CSV of its own; --json and --csv do not apply");
    LabelSeries series(options, o.series);
    series.compute(o.input);
    if (series.windows().empty()) fail(o.input, "no window of the series holds a frame");
    emit(series.csv(), o.output);
    return;
  }
  RunClassifier run(options);
  run.compute(o.input);
  if (o.strict && run.steadiness().checked && !run.steadiness().steady)
    fail(o.input, "not steady (--strict): " + run.steadiness().drifting.front());
  if (o.strict && run.classifier().phase() == Phase::undecided)
    fail(o.input, "undecided (--strict): " + run.classifier().remarks().front());
  for (const std::string& w : run.warnings()) log::warn(o.input + ": " + w);
  if (!o.csv.empty()) {
    PhaseTable row;
    row.add(run, o.protocol, o.start_amplitude);
    row.write_csv(o.csv);
  }
  if (o.json)
    emit(classify_json_report(run, o.protocol, o.start_amplitude, options.thresholds), o.output);
  else if (!o.quiet || !o.output.empty())
    emit(text_report(run, o.protocol), o.output);
}

}  // namespace

void add_classify_command(CLI::App& app) {
  auto o = std::make_shared<ClassifyCommand>();
  CLI::App* cmd =
      app.add_subcommand("classify",
                         "phase label of a run (cluster, RCP-G, PC-G, L-G, homogeneous-gas, homogeneous-liquid, "
                         "traveling-wave) from its last steady frames, with evidence and margin (docs/phases.md)");
  cmd->add_option("input", o->input, "H5MD trajectory")->required();
  add_classify_options(*cmd, o->classify);
  cmd->add_flag("--json", o->json, "JSON instead of text");
  cmd->add_option("-o,--output", o->output, "write the report to this file instead of stdout");
  cmd->add_option("--csv", o->csv, "also write the run as a one-row phase-diagram table (see table)");
  cmd->add_option("--protocol", o->protocol,
                  "initial-state protocol to record (random, anneal, swap; default: the run's init mode)");
  cmd->add_option("--start-amplitude", o->start_amplitude,
                  "A/d of the run whose frame started this one (anneal, swap), for the swap test of table");
  cmd->add_option("--series", o->series,
                  "the label over time: classify windows of SERIES seconds along the run, one CSV row each "
                  "(label, margin, evidence; scripts/plot_label_series.py draws it)")
      ->check(usage::positive());
  cmd->add_flag("--strict", o->strict,
                "refuse (exit 1) a run whose energies never became steady, or whose evidence fits no phase");
  cmd->add_flag("-q,--quiet", o->quiet, "no report on stdout (with --csv); warnings stay");
  cmd->callback([o] { run_classify(*o); });
}

}  // namespace granvdw
