#include "phase/phase_table.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <tuple>

#include "granvdw/error.hpp"
#include "io/number_format.hpp"
#include "io/text_writer.hpp"

namespace granvdw {
namespace {

const std::vector<std::string> kColumns = {
    "path", "A_d", "phi", "eps", "hamaker", "g", "seed", "protocol", "N",
    "label", "margin", "nearest", "metastable", "steady", "steady_step", "frames", "first_step", "last_step",
    "gas_fraction", "dense_fraction", "phi_pmax", "crystalline_fraction", "fcc_fraction", "hcp_fraction",
    "z_gas", "z_dense", "z_mean", "x_amplitude", "x_mode", "largest_aggregate", "largest_solid_cluster",
    "wave_amplitude", "two_peak_frames", "warnings"};

// What the Markdown table shows, with its heading.
const std::vector<std::pair<const char*, const char*>> kMarkdown = {
    {"A_d", "A/d"}, {"phi", "phi"}, {"eps", "eps"}, {"hamaker", "hamaker (J)"}, {"g", "g"}, {"seed", "seed"},
    {"protocol", "protocol"}, {"label", "label"}, {"margin", "margin"}, {"metastable", "metastable"},
    {"steady", "steady"}, {"gas_fraction", "gas"}, {"phi_pmax", "phi_pmax"},
    {"crystalline_fraction", "crystalline"}, {"fcc_fraction", "fcc"}, {"z_gas", "Z gas"},
    {"z_dense", "Z dense"}, {"x_amplitude", "x amp"}, {"largest_solid_cluster", "largest solid"}};

// Empty for NaN: a missing number.
std::string number(double v) {
  std::string s;
  if (!std::isnan(v)) io::append_real(s, v);
  return s;
}
std::string integer(std::int64_t v) {
  std::string s;
  io::append_integer(s, v);
  return s;
}

double parse(const std::string& s) {
  if (s.empty()) return NAN;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() ? v : NAN;
}

// RFC 4180: quote fields holding the separator or a quote.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + '"';
}

std::vector<std::string> split_csv(const std::string& line, const std::string& where) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  if (quoted) fail(where, "unterminated quoted field");
  return out;
}

// Sort key of a row; missing numbers sort last.
std::vector<double> sort_key(const PhaseTable::Row& r) {
  std::vector<double> k;
  for (const char* c : {"eps", "hamaker", "g", "phi", "A_d", "seed"}) {
    const double v = parse(r[PhaseTable::column(c)]);
    k.push_back(std::isnan(v) ? INFINITY : v);
  }
  return k;
}

std::string markdown_cell(const std::string& name, const std::string& value) {
  const double v = parse(value);
  if (name == "label" || name == "protocol" || name == "metastable" || name == "steady" || name == "seed" ||
      std::isnan(v))
    return value;
  char buf[32];
  std::snprintf(buf, sizeof buf, name == "hamaker" ? "%.2g" : "%.3g", v);
  return buf;
}

}  // namespace

const std::vector<std::string>& PhaseTable::columns() { return kColumns; }

std::size_t PhaseTable::column(const std::string& name) {
  const auto it = std::find(kColumns.begin(), kColumns.end(), name);
  if (it == kColumns.end()) fail("phase table", "no column \"" + name + "\"");
  return static_cast<std::size_t>(it - kColumns.begin());
}

void PhaseTable::add(const RunClassifier& run, const std::string& protocol) {
  Row r(kColumns.size());
  const auto set = [&](const char* name, std::string value) { r[column(name)] = std::move(value); };
  const RunParameters& p = run.parameters();
  const Evidence e = run.evidence().evidence();
  const PhaseClassifier& c = run.classifier();
  const Steadiness& s = run.steadiness();
  set("path", run.path());
  set("A_d", number(p.amplitude_d));
  set("phi", number(p.filling_fraction));
  set("eps", number(p.restitution));
  set("hamaker", number(p.hamaker));
  set("g", number(p.gravity));
  set("seed", p.seed >= 0 ? integer(p.seed) : "");
  set("protocol", protocol.empty() ? p.init_mode : protocol);
  set("N", integer(static_cast<std::int64_t>(e.particles)));
  set("label", to_string(c.phase()));
  set("margin", number(c.margin()));
  const Criterion& n = c.nearest();
  set("nearest", n.quantity + " " + n.relation + " " + n.threshold_name);
  set("steady", !s.checked ? "unchecked" : s.steady ? "yes" : "no");
  set("steady_step", s.checked ? integer(s.start_step) : "");
  set("frames", integer(static_cast<std::int64_t>(run.frame_steps().size())));
  set("first_step", integer(run.frame_steps().front()));
  set("last_step", integer(run.frame_steps().back()));
  set("gas_fraction", number(e.gas_fraction));
  set("dense_fraction", number(e.dense_fraction));
  set("phi_pmax", number(e.phi_pmax));
  set("crystalline_fraction", number(e.crystalline_fraction));
  set("fcc_fraction", number(e.fcc_fraction));
  set("hcp_fraction", number(e.hcp_fraction));
  set("z_gas", number(e.z_gas));
  set("z_dense", number(e.z_dense));
  set("z_mean", number(e.z_mean));
  set("x_amplitude", number(e.x_amplitude));
  set("x_mode", integer(e.x_mode));
  set("largest_aggregate", number(e.largest_aggregate));
  set("largest_solid_cluster", number(e.largest_solid_cluster));
  set("wave_amplitude", number(e.wave_amplitude));
  set("two_peak_frames", number(e.two_peak_frames));
  std::string w;
  for (const std::string& line : run.warnings()) w += (w.empty() ? "" : " | ") + line;
  std::replace(w.begin(), w.end(), '\n', ' ');
  set("warnings", w);
  rows_.push_back(std::move(r));
}

void PhaseTable::read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, std::string("cannot open: ") + std::strerror(errno));
  std::string line;
  if (!std::getline(in, line)) fail(path, "empty file, expected a header line");
  std::vector<std::size_t> where;
  for (std::string name : split_csv(line, path + ":1")) {
    if (name == "H") name = "hamaker";  // the column's name in tables written before
    if (std::find(kColumns.begin(), kColumns.end(), name) == kColumns.end())
      fail(path + ":1", "unknown column \"" + name + "\"");
    where.push_back(column(name));
  }
  for (std::size_t ln = 2; std::getline(in, line); ++ln) {
    if (line.empty()) continue;
    const std::vector<std::string> fields = split_csv(line, path + ":" + std::to_string(ln));
    if (fields.size() != where.size())
      fail(path + ":" + std::to_string(ln), std::to_string(fields.size()) + " fields under a header of " +
                                                std::to_string(where.size()));
    Row r(kColumns.size());
    for (std::size_t i = 0; i < fields.size(); ++i) r[where[i]] = fields[i];
    rows_.push_back(std::move(r));
  }
}

void PhaseTable::finish() {
  const std::size_t proto = column("protocol");
  std::stable_sort(rows_.begin(), rows_.end(), [&](const Row& a, const Row& b) {
    const auto ka = sort_key(a), kb = sort_key(b);
    return ka != kb ? ka < kb : a[proto] < b[proto];
  });
  const std::size_t label = column("label"), meta = column("metastable");
  const auto point = [&](const Row& r) {
    std::vector<std::string> k;
    for (const char* c : {"A_d", "phi", "eps", "hamaker", "g", "seed"}) k.push_back(r[column(c)]);
    return k;
  };
  std::map<std::vector<std::string>, std::pair<std::set<std::string>, std::set<std::string>>> groups;
  for (const Row& r : rows_)
    if (r[label] != "failed") {
      auto& [protocols, labels] = groups[point(r)];
      protocols.insert(r[proto]);
      labels.insert(r[label]);
    }
  for (Row& r : rows_) {
    const auto it = groups.find(point(r));
    if (it == groups.end() || it->second.first.size() < 2) continue;
    r[meta] = it->second.second.size() > 1 ? "yes" : "no";
  }
}

void PhaseTable::write_csv(const std::string& path) const {
  io::TextWriter out(path, ',');
  std::string header;
  for (const std::string& c : kColumns) header += (header.empty() ? "" : ",") + c;
  out.line(header);
  out.set_columns(kColumns.size());
  for (const Row& r : rows_) {
    for (const std::string& f : r) out.text(csv_field(f));
    out.end_row();
  }
  out.close();
}

void PhaseTable::write_markdown(const std::string& path, const std::string& appendix) const {
  io::TextWriter out(path, '|');
  std::string head = "|", rule = "|";
  for (const auto& [name, title] : kMarkdown) {
    head += std::string(" ") + title + " |";
    rule += "---|";
  }
  out.line("# Phase diagram\n");
  out.line(head);
  out.line(rule);
  for (const Row& r : rows_) {
    std::string line = "|";
    for (const auto& [name, title] : kMarkdown) {
      line += ' ';
      line += markdown_cell(name, r[column(name)]);
      line += " |";
    }
    out.line(line);
  }
  if (!appendix.empty()) {
    out.line("");
    out.line(appendix);
  }
  out.close();
}

std::vector<PhaseTable::Boundary> PhaseTable::rcp_pc_boundary() const {
  using Key = std::tuple<double, double, double, double>;  // eps, phi, H, g
  std::map<Key, std::pair<std::vector<double>, std::vector<double>>> groups;  // RCP-G, PC-G amplitudes
  for (const Row& r : rows_) {
    const std::string& l = r[column("label")];
    if ((l != "RCP-G" && l != "PC-G") || r[column("metastable")] == "yes") continue;
    const Key k{parse(r[column("eps")]), parse(r[column("phi")]), parse(r[column("hamaker")]), parse(r[column("g")])};
    const double a = parse(r[column("A_d")]);
    if (std::isnan(a) || std::isnan(std::get<0>(k))) continue;
    (l == "RCP-G" ? groups[k].first : groups[k].second).push_back(a);
  }
  std::vector<Boundary> out;
  for (const auto& [k, amps] : groups) {
    const auto& [rcp, pc] = amps;
    if (rcp.empty() || pc.empty()) continue;
    const double a_pc = *std::min_element(pc.begin(), pc.end());
    double a_rcp = -INFINITY;
    for (double a : rcp)
      if (a < a_pc) a_rcp = std::max(a_rcp, a);
    if (!std::isfinite(a_rcp)) continue;
    const auto [eps, phi, h, g] = k;
    out.push_back({h, g, phi, {eps, 0.5 * (a_rcp + a_pc), 0.5 * (a_pc - a_rcp)}});
  }
  return out;
}

}  // namespace granvdw
