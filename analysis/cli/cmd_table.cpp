// granvdw-analyze table: the phase-diagram table of many runs (CSV and
// Markdown), with metastable points marked and, on request, the RCP-G/PC-G
// boundary fitted to c1 A^c2 = 1 - eps^2 (docs/phases.md).
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "classify_cli.hpp"
#include "commands.hpp"
#include "granvdw/error.hpp"
#include "granvdw/log.hpp"
#include "granvdw/output_file.hpp"
#include "io/number_format.hpp"
#include "io/text_writer.hpp"
#include "phase/boundary_fit.hpp"
#include "phase/phase_table.hpp"
#include "phase/run_classifier.hpp"

namespace granvdw {
namespace {

struct TableCommand {
  std::vector<std::string> inputs;
  std::string output, markdown, boundary, protocol;
  ClassifyCli classify;
};

// Fits the boundary of each (hamaker, g) over all phi; the text for the Markdown
// file, and the points with their fit as CSV when `path` is given.
std::string fit_boundaries(const PhaseTable& table, const std::string& path) {
  std::map<std::pair<double, double>, std::vector<PhaseTable::Boundary>> groups;
  for (const PhaseTable::Boundary& b : table.rcp_pc_boundary()) groups[{b.hamaker, b.gravity}].push_back(b);
  std::string text = "## RCP-G/PC-G boundary, c1 A^c2 = 1 - eps^2\n";
  if (groups.empty()) text += "\nNo (eps, phi) with both RCP-G and PC-G runs: nothing to fit.\n";
  std::optional<io::TextWriter> csv;
  if (!path.empty()) {
    csv.emplace(path, ',');
    csv->line("H,g,phi,eps,A_d,sigma_A_d,fit_A_d,c1,c1_error,c2,c2_error");
    csv->set_columns(11);
  }
  char buf[400];
  for (const auto& [key, pts] : groups) {
    std::vector<BoundaryPoint> points;
    for (const auto& b : pts) points.push_back(b.point);
    BoundaryFit fit;
    std::snprintf(buf, sizeof buf, "\nH = %g J, g = %g m/s^2: %zu boundary points\n", key.first, key.second,
                  points.size());
    text += buf;
    bool fitted = false;
    try {
      fit.compute(points);
      fitted = true;
      std::snprintf(buf, sizeof buf,
                    "c1 = %.4g +- %.2g, c2 = %.4g +- %.2g (correlation %.2f), chi2 = %.3g for %zu degrees of "
                    "freedom\n",
                    fit.c1(), fit.c1_error(), fit.c2(), fit.c2_error(), fit.correlation(), fit.chi2(), fit.dof());
      text += buf;
    } catch (const Error& e) {
      text += std::string("no fit: ") + e.what() + "\n";
    }
    for (const auto& b : pts) {
      std::snprintf(buf, sizeof buf, "- phi %g, eps %g: A/d = %.4g +- %.2g\n", b.phi, b.point.restitution,
                    b.point.amplitude, b.point.sigma);
      text += buf;
      if (!csv) continue;
      for (double v : {key.first, key.second, b.phi, b.point.restitution, b.point.amplitude, b.point.sigma})
        csv->real(v);
      if (fitted) {
        for (double v : {fit.amplitude_at(b.point.restitution), fit.c1(), fit.c1_error(), fit.c2(), fit.c2_error()})
          csv->real(v);
      } else {
        for (int k = 0; k < 5; ++k) csv->text("");
      }
      csv->end_row();
    }
  }
  if (csv) csv->close();
  return text;
}

void run_table(const TableCommand& o) {
  const ClassifyOptions options = resolve(o.classify);
  const std::string md =
      o.markdown.empty() ? std::filesystem::path(o.output).replace_extension(".md").string() : o.markdown;
  for (const std::string& in : o.inputs) io::protect_input(in);
  for (const std::string& out : {o.output, md, o.boundary})
    if (!out.empty()) io::refuse_input_as_output(out);
  PhaseTable table;
  for (const std::string& in : o.inputs) {
    if (std::filesystem::path(in).extension() == ".csv") {
      table.read_csv(in);
      continue;
    }
    RunClassifier run(options);
    run.compute(in);
    for (const std::string& w : run.warnings()) log::warn(in + ": " + w);
    table.add(run, o.protocol);
  }
  table.finish();
  table.write_csv(o.output);
  const std::string appendix = o.boundary.empty() ? std::string() : fit_boundaries(table, o.boundary);
  table.write_markdown(md, appendix);
  if (!appendix.empty()) io::write_stdout(appendix);
  log::info("table: " + std::to_string(table.size()) + " runs to " + o.output + " and " + md);
}

}  // namespace

void add_table_command(CLI::App& app) {
  auto o = std::make_shared<TableCommand>();
  CLI::App* cmd = app.add_subcommand(
      "table",
      "phase-diagram table of many runs: one row each with A/d, phi, eps, hamaker, g, seed, protocol, label, "
      "margin and evidence (CSV and Markdown); metastable points marked");
  cmd->add_option("inputs", o->inputs,
                  "H5MD runs (classified here) and/or tables written by table or classify --csv (merged)")
      ->required();
  cmd->add_option("-o,--output", o->output, "CSV file to write")->required();
  cmd->add_option("--markdown", o->markdown, "Markdown file to write (default: OUTPUT with .md)");
  cmd->add_option("--protocol", o->protocol, "protocol to record for the H5MD inputs (default: their init mode)");
  cmd->add_option("--boundary", o->boundary,
                  "fit the RCP-G/PC-G boundary, c1 A^c2 = 1 - eps^2, and write its points and fit to this CSV");
  add_classify_options(*cmd, o->classify);
  cmd->callback([o] { run_table(*o); });
}

}  // namespace granvdw
