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

const std::vector<std::string> kColumns = {"path",
                                           "A_d",
                                           "phi",
                                           "eps",
                                           "hamaker",
                                           "g",
                                           "h0",
                                           "U0",
                                           "shift_c",
                                           "damping_mass",
                                           "eps_pair",
                                           "eps_wall",
                                           "seed",
                                           "protocol",
                                           "start_A_d",
                                           "N",
                                           "label",
                                           "margin",
                                           "nearest",
                                           "metastable",
                                           "swap_test",
                                           "steady",
                                           "steady_step",
                                           "frames",
                                           "first_step",
                                           "last_step",
                                           "isolated_fraction",
                                           "gas_phi",
                                           "free_fraction",
                                           "gas_fraction",
                                           "dense_fraction",
                                           "phi_pmax",
                                           "phi_pmax_all",
                                           "q6_hcp_weight",
                                           "q6_hcp_sharpness",
                                           "q6_fcc_weight",
                                           "q6_fcc_sharpness",
                                           "q6_sharpness",
                                           "crystalline_fraction",
                                           "fcc_fraction",
                                           "hcp_fraction",
                                           "z_gas",
                                           "z_dense",
                                           "z_mean",
                                           "z12_fraction",
                                           "r_gmin",
                                           "z_gmin_mean",
                                           "z_gmin_width",
                                           "z_shell_width",
                                           "gr_second_peak",
                                           "x_amplitude",
                                           "x_mode",
                                           "largest_aggregate",
                                           "solid_clusters",
                                           "largest_solid_cluster",
                                           "xi12_clusters",
                                           "largest_xi12_cluster",
                                           "plug_x_amplitude",
                                           "plug_z_amplitude",
                                           "plug_oscillates",
                                           "wave_amplitude",
                                           "two_peak_frames",
                                           "warnings"};

// What the Markdown table shows, with its heading.
const std::vector<std::pair<const char*, const char*>> kMarkdown = {{"A_d", "A/d"},
                                                                    {"phi", "phi"},
                                                                    {"eps", "eps"},
                                                                    {"hamaker", "hamaker (J)"},
                                                                    {"g", "g"},
                                                                    {"h0", "h0 (m)"},
                                                                    {"damping_mass", "damping"},
                                                                    {"seed", "seed"},
                                                                    {"protocol", "protocol"},
                                                                    {"label", "label"},
                                                                    {"margin", "margin"},
                                                                    {"metastable", "metastable"},
                                                                    {"swap_test", "swap test"},
                                                                    {"steady", "steady"},
                                                                    {"gas_phi", "phi gas"},
                                                                    {"phi_pmax", "phi_pmax"},
                                                                    {"phi_pmax_all", "phi_pmax all"},
                                                                    {"q6_sharpness", "q6 sharp"},
                                                                    {"z_dense", "Z dense"},
                                                                    {"z_gmin_mean", "Z g(r) min"},
                                                                    {"largest_xi12_cluster", "largest xi12"},
                                                                    {"plug_oscillates", "oscillates"}};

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
  for (const char* c : {"eps", "hamaker", "h0", "shift_c", "g", "phi", "A_d", "seed"}) {
    const double v = parse(r[PhaseTable::column(c)]);
    k.push_back(std::isnan(v) ? INFINITY : v);
  }
  return k;
}

std::string markdown_cell(const std::string& name, const std::string& value) {
  const double v = parse(value);
  if (name == "label" || name == "protocol" || name == "metastable" || name == "swap_test" || name == "steady" ||
      name == "damping_mass" || name == "seed" || name == "plug_oscillates" || std::isnan(v))
    return value;
  char buf[32];
  std::snprintf(buf, sizeof buf, name == "hamaker" || name == "h0" || name == "U0" ? "%.2g" : "%.3g", v);
  return buf;
}

}  // namespace

const std::vector<std::string>& PhaseTable::columns() { return kColumns; }

std::size_t PhaseTable::column(const std::string& name) {
  const auto it = std::find(kColumns.begin(), kColumns.end(), name);
  if (it == kColumns.end()) fail("phase table", "no column \"" + name + "\"");
  return static_cast<std::size_t>(it - kColumns.begin());
}

void PhaseTable::add(const RunClassifier& run, const std::string& protocol, double start_amplitude) {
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
  set("h0", number(p.h0));
  set("U0", number(p.U0));
  set("shift_c", number(p.shift_c));
  set("damping_mass", p.damping_mass);
  set("eps_pair", number(p.restitution_pair));
  set("eps_wall", number(p.restitution_wall));
  set("seed", p.seed >= 0 ? integer(p.seed) : "");
  set("protocol", protocol.empty() ? p.init_mode : protocol);
  set("start_A_d", number(start_amplitude));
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
  set("isolated_fraction", number(e.isolated_fraction));
  set("gas_phi", number(e.gas_phi));
  set("free_fraction", number(e.free_fraction));
  set("gas_fraction", number(e.gas_fraction));
  set("dense_fraction", number(e.dense_fraction));
  set("phi_pmax", number(e.phi_pmax));
  set("phi_pmax_all", number(e.phi_pmax_all));
  set("q6_hcp_weight", number(e.q6_hcp.weight));
  set("q6_hcp_sharpness", number(e.q6_hcp.sharpness));
  set("q6_fcc_weight", number(e.q6_fcc.weight));
  set("q6_fcc_sharpness", number(e.q6_fcc.sharpness));
  set("q6_sharpness", number(e.q6_sharpness));
  set("crystalline_fraction", number(e.crystalline_fraction));
  set("fcc_fraction", number(e.fcc_fraction));
  set("hcp_fraction", number(e.hcp_fraction));
  set("z_gas", number(e.z_gas));
  set("z_dense", number(e.z_dense));
  set("z_mean", number(e.z_mean));
  set("z12_fraction", number(e.z12_fraction));
  set("r_gmin", number(e.shell.r_min));
  set("z_gmin_mean", number(e.shell.z_mean));
  set("z_gmin_width", number(e.shell.z_width));
  set("z_shell_width", number(e.z_shell_width));
  set("gr_second_peak", number(e.shell.second_peak));
  set("x_amplitude", number(e.x_amplitude));
  set("x_mode", integer(e.x_mode));
  set("largest_aggregate", number(e.largest_aggregate));
  set("solid_clusters", number(e.solid_clusters));
  set("largest_solid_cluster", number(e.largest_solid_cluster));
  set("xi12_clusters", number(e.xi12_clusters));
  set("largest_xi12_cluster", number(e.largest_xi12_cluster));
  set("plug_x_amplitude", number(e.plug.x.amplitude));
  set("plug_z_amplitude", number(e.plug.z.amplitude));
  set("plug_oscillates", e.plug.x.oscillates && e.plug.z.oscillates ? "x,z"
                         : e.plug.x.oscillates                      ? "x"
                         : e.plug.z.oscillates                      ? "z"
                                                                    : "no");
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
      fail(path + ":" + std::to_string(ln),
           std::to_string(fields.size()) + " fields under a header of " + std::to_string(where.size()));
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
  const std::size_t label = column("label"), meta = column("metastable"), swap = column("swap_test");
  const auto key = [&](const Row& r, const std::string& amplitude) {
    std::vector<std::string> k{amplitude};
    for (const char* c : {"phi", "eps", "hamaker", "h0", "shift_c", "damping_mass", "g", "seed"})
      k.push_back(r[column(c)]);
    return k;
  };
  const auto point = [&](const Row& r) { return key(r, r[column("A_d")]); };
  // Metastability compares a random start with a start from a homogeneous
  // state (anneal) only; the swap test is evidence of its own.
  std::map<std::vector<std::string>, std::set<std::string>> random_labels, anneal_labels;
  for (const Row& r : rows_) {
    if (r[label] == "failed" || r[label].empty()) continue;
    if (r[proto] == "random") random_labels[point(r)].insert(r[label]);
    if (r[proto] == "anneal") anneal_labels[point(r)].insert(r[label]);
  }
  const auto only = [](const std::map<std::vector<std::string>, std::set<std::string>>& m,
                       const std::vector<std::string>& k) -> std::string {
    const auto it = m.find(k);
    return it != m.end() && it->second.size() == 1 ? *it->second.begin() : std::string();
  };
  for (Row& r : rows_) {
    r[meta].clear();
    r[swap].clear();
    if (r[label] == "failed" || r[label].empty()) continue;
    const auto k = point(r);
    if ((r[proto] == "random" || r[proto] == "anneal") && random_labels.count(k) && anneal_labels.count(k)) {
      std::set<std::string> all = random_labels[k];
      all.insert(anneal_labels[k].begin(), anneal_labels[k].end());
      r[meta] = all.size() > 1 ? "yes" : "no";
    }
    if (r[proto] != "swap" || r[column("start_A_d")].empty()) continue;
    const std::string here = only(random_labels, k), there = only(random_labels, key(r, r[column("start_A_d")]));
    if (here.empty() || there.empty() || here == there) continue;
    r[swap] = r[label] == there ? "keeps-start" : r[label] == here ? "follows-A" : "neither";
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
  using Key = std::tuple<double, double, double, double>;                     // eps, phi, hamaker, g
  std::map<Key, std::pair<std::vector<double>, std::vector<double>>> groups;  // RCP-G, PC-G amplitudes
  for (const Row& r : rows_) {
    const std::string& l = r[column("label")];
    // Only starts without a structure of their own: a swap, crystal or other
    // file start carries the state of another run.
    const std::string& proto = r[column("protocol")];
    if ((l != "RCP-G" && l != "PC-G") || r[column("metastable")] == "yes" ||
        !(proto == "random" || proto == "anneal" || proto.empty()))
      continue;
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
