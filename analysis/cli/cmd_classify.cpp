// granvdw-analyze classify: the phase label of a run with its evidence and
// margin (docs/phases.md), as text, JSON, or a one-row phase-diagram CSV.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "granvdw/error.hpp"
#include "granvdw/log.hpp"
#include "io/json_writer.hpp"
#include "io/output_file.hpp"
#include "io/text_writer.hpp"
#include "phase/classify_cli.hpp"
#include "phase/phase_table.hpp"
#include "phase/run_classifier.hpp"

namespace granvdw {
namespace {

struct ClassifyCommand {
  std::string input, output, csv, protocol;
  ClassifyCli classify;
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
  std::snprintf(buf, sizeof buf, "%s: %s  (margin %.3f, nearest: %s %s %s)\n", run.path().c_str(),
                to_string(c.phase()), c.margin(), c.nearest().quantity.c_str(), c.nearest().relation.c_str(),
                c.nearest().threshold_name.c_str());
  out += buf;
  std::snprintf(buf, sizeof buf, "  run         A/d %g  phi %g  eps %g  H %g J  g %g m/s^2  seed %lld  %s  N %zu\n",
                p.amplitude_d, p.filling_fraction, p.restitution, p.hamaker, p.gravity,
                static_cast<long long>(p.seed), (protocol.empty() ? p.init_mode : protocol).c_str(), e.particles);
  out += buf;
  if (!s.checked)
    out += "  steady      not checked (no energy series)\n";
  else
    out += std::string("  steady      ") + (s.steady ? "yes, from step " : "NO (transient cut at step ") +
           std::to_string(s.start_step) + (s.steady ? "\n" : ")\n");
  std::snprintf(buf, sizeof buf, "  frames      %zu, steps %lld to %lld\n", run.frame_steps().size(),
                static_cast<long long>(run.frame_steps().front()), static_cast<long long>(run.frame_steps().back()));
  out += buf;
  std::snprintf(buf, sizeof buf,
                "  evidence    gas fraction          %.3f\n"
                "              dense fraction        %.3f  (phi_loc >= dense threshold)\n"
                "              phi_pmax              %.3f\n"
                "              crystalline fraction  %.3f  of the dense part (fcc %.3f, hcp %.3f)\n"
                "              mean Z                gas %.2f, dense %.2f, all %.2f\n"
                "              x-profile amplitude   %.3f  (k = %d; a uniform gas gives %.3f)\n"
                "              largest aggregate     %.3f  of the particles\n"
                "              largest solid cluster %.0f particles\n"
                "              z-profile waves       rms %.3f, two-peak frames %.2f\n",
                e.gas_fraction, e.dense_fraction, e.phi_pmax, e.crystalline_fraction, e.fcc_fraction, e.hcp_fraction,
                e.z_gas, e.z_dense, e.z_mean, e.x_amplitude, e.x_mode, e.x_noise, e.largest_aggregate,
                e.largest_solid_cluster, e.wave_amplitude, e.two_peak_frames);
  out += buf;
  const char* lead = "  decisions   ";
  for (const Decision& d : c.decisions()) {
    out += lead + d.question + "? " + (d.answer() ? "yes" : "no") + (d.conjunction ? "" : " (either)") + "\n";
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

std::string json_report(const RunClassifier& run, const std::string& protocol, const PhaseThresholds& t) {
  const RunParameters& p = run.parameters();
  const Evidence e = run.evidence().evidence();
  const PhaseClassifier& c = run.classifier();
  const Steadiness& s = run.steadiness();
  io::JsonWriter j;
  const auto real = [&](const char* k, double v) {
    j.key(k);
    j.value(v);
  };
  const auto text = [&](const char* k, const std::string& v) {
    j.key(k);
    j.value(std::string_view(v));
  };
  j.begin_object();
  text("file", run.path());
  text("label", to_string(c.phase()));
  real("margin", c.margin());
  j.key("nearest");
  criterion_json(j, c.nearest());
  j.key("parameters");
  j.begin_object();
  real("A_d", p.amplitude_d);
  real("phi", p.filling_fraction);
  real("eps", p.restitution);
  real("H", p.hamaker);
  real("g", p.gravity);
  j.key("seed");
  j.value(p.seed);
  text("protocol", protocol.empty() ? p.init_mode : protocol);
  text("vdw_model", p.vdw_model);
  j.key("particles");
  j.value(static_cast<std::int64_t>(e.particles));
  j.end_object();
  j.key("steady");
  j.begin_object();
  j.key("checked");
  j.value(s.checked);
  j.key("steady");
  j.value(s.steady);
  j.key("start_step");
  j.value(s.start_step);
  j.end_object();
  j.key("frame_steps");
  j.begin_array(true);
  for (std::int64_t st : run.frame_steps()) j.value(st);
  j.end_array();
  j.key("evidence");
  j.begin_object();
  real("gas_fraction", e.gas_fraction);
  real("dense_fraction", e.dense_fraction);
  real("phi_pmax", e.phi_pmax);
  real("crystalline_fraction", e.crystalline_fraction);
  real("fcc_fraction", e.fcc_fraction);
  real("hcp_fraction", e.hcp_fraction);
  real("z_gas", e.z_gas);
  real("z_dense", e.z_dense);
  real("z_mean", e.z_mean);
  real("x_amplitude", e.x_amplitude);
  j.key("x_mode");
  j.value(static_cast<std::int64_t>(e.x_mode));
  real("x_noise", e.x_noise);
  real("largest_aggregate", e.largest_aggregate);
  real("largest_solid_cluster", e.largest_solid_cluster);
  real("wave_amplitude", e.wave_amplitude);
  real("two_peak_frames", e.two_peak_frames);
  j.end_object();
  j.key("decisions");
  j.begin_array();
  for (const Decision& d : c.decisions()) {
    j.begin_object();
    text("question", d.question);
    j.key("answer");
    j.value(d.answer());
    text("combine", d.conjunction ? "all" : "any");
    real("robustness", d.robustness);
    j.key("criteria");
    j.begin_array();
    for (const Criterion& k : d.criteria) criterion_json(j, k);
    j.end_array();
    j.end_object();
  }
  j.end_array();
  j.key("thresholds");
  j.begin_object();
  for (const auto& [name, value] : threshold_values(t)) real(name.c_str(), value);
  j.end_object();
  j.key("warnings");
  j.begin_array();
  for (const std::string& w : run.warnings()) j.value(std::string_view(w));
  j.end_array();
  j.end_object();
  return j.str() + "\n";
}

void emit(const std::string& text, const std::string& path) {
  if (path.empty()) {
    std::fputs(text.c_str(), stdout);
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
  RunClassifier run(options);
  run.compute(o.input);
  if (o.strict && run.steadiness().checked && !run.steadiness().steady)
    fail(o.input, "not steady (--strict): " + run.steadiness().drifting.front());
  for (const std::string& w : run.warnings()) log::warn(o.input + ": " + w);
  if (!o.csv.empty()) {
    PhaseTable row;
    row.add(run, o.protocol);
    row.write_csv(o.csv);
  }
  if (o.json)
    emit(json_report(run, o.protocol, options.thresholds), o.output);
  else if (!o.quiet || !o.output.empty())
    emit(text_report(run, o.protocol), o.output);
}

}  // namespace

void add_classify_command(CLI::App& app) {
  auto o = std::make_shared<ClassifyCommand>();
  CLI::App* cmd = app.add_subcommand(
      "classify", "phase label of a run (cluster, RCP-G, PC-G, L-G, homogeneous-gas, homogeneous-liquid, "
                  "traveling-wave) from its last steady frames, with evidence and margin (docs/phases.md)");
  cmd->add_option("input", o->input, "H5MD trajectory")->required();
  add_classify_options(*cmd, o->classify);
  cmd->add_flag("--json", o->json, "JSON instead of text");
  cmd->add_option("-o,--output", o->output, "write the report to this file instead of stdout");
  cmd->add_option("--csv", o->csv, "also write the run as a one-row phase-diagram table (see table)");
  cmd->add_option("--protocol", o->protocol,
                  "initial-state protocol to record (random, anneal, swap; default: the run's init mode)");
  cmd->add_flag("--strict", o->strict, "refuse (exit 1) a run whose energies never became steady");
  cmd->add_flag("-q,--quiet", o->quiet, "no report on stdout (with --csv); warnings stay");
  cmd->callback([o] { run_classify(*o); });
}

}  // namespace granvdw
