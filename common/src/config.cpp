#include "granvdw/config.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <toml++/toml.h>

#include "granvdw/error.hpp"
#include "granvdw/params.hpp"

namespace granvdw {
namespace {

using Setter = std::function<void(Config&, const toml::node&, const std::string& where)>;

double as_double(const toml::node& n, const std::string& where) {
  if (auto v = n.value_exact<double>()) return *v;
  if (auto v = n.value_exact<std::int64_t>()) return static_cast<double>(*v);
  fail(where, "expected a number");
}
std::int64_t as_int(const toml::node& n, const std::string& where) {
  if (auto v = n.value_exact<std::int64_t>()) return *v;
  if (auto v = n.value_exact<double>())  // accept 1e8 for a step count
    if (std::isfinite(*v) && std::floor(*v) == *v && std::fabs(*v) < 9e18)
      return static_cast<std::int64_t>(*v);
  fail(where, "expected an integer");
}
bool as_bool(const toml::node& n, const std::string& where) {
  if (auto v = n.value_exact<bool>()) return *v;
  fail(where, "expected true or false");
}
std::string as_string(const toml::node& n, const std::string& where) {
  if (auto v = n.value_exact<std::string>()) return *v;
  fail(where, "expected a string");
}
template <class E>
E as_enum(const toml::node& n, const std::string& where,
          std::initializer_list<std::pair<const char*, E>> choices) {
  const std::string s = as_string(n, where);
  std::string names;
  for (auto& [name, value] : choices) {
    if (s == name) return value;
    names += std::string(names.empty() ? "" : ", ") + "\"" + name + "\"";
  }
  fail(where, "\"" + s + "\" is not one of " + names);
}

#define NUM(field) [](Config& c, const toml::node& n, const std::string& w) { c.field = as_double(n, w); }
#define INT(field) [](Config& c, const toml::node& n, const std::string& w) { c.field = as_int(n, w); }
#define BOOL(field) [](Config& c, const toml::node& n, const std::string& w) { c.field = as_bool(n, w); }

const std::map<std::string, Setter>& setters() {
  static const std::map<std::string, Setter> s = {
      {"particles.diameter", NUM(particles.diameter)},
      {"particles.density", NUM(particles.density)},
      {"contact.stiffness", NUM(contact.stiffness)},
      {"contact.restitution", NUM(contact.restitution)},
      {"contact.wall_restitution", NUM(contact.wall_restitution)},
      {"vdw.model",
       [](Config& c, const toml::node& n, const std::string& w) {
         c.vdw.model = as_enum<VdwModel>(n, w, {{"shifted", VdwModel::shifted},
                                                {"original", VdwModel::original},
                                                {"off", VdwModel::off}});
       }},
      {"vdw.hamaker", NUM(vdw.hamaker)},
      {"vdw.range", NUM(vdw.range)},
      {"vdw.h0", NUM(vdw.h0)},
      {"vdw.shift_c", NUM(vdw.shift_c)},
      {"box.lx", NUM(box.lx)},
      {"box.ly", NUM(box.ly)},
      {"box.lz", NUM(box.lz)},
      {"drive.amplitude", NUM(drive.amplitude)},
      {"drive.frequency", NUM(drive.frequency)},
      {"system.filling_fraction",
       [](Config& c, const toml::node& n, const std::string& w) {
         c.system.filling_fraction = as_double(n, w);
         c.system.n_particles.reset();
       }},
      {"system.n_particles",
       [](Config& c, const toml::node& n, const std::string& w) {
         c.system.n_particles = as_int(n, w);
         c.system.filling_fraction.reset();
       }},
      {"gravity.g", NUM(gravity.g)},
      {"gravity.ramp_time", NUM(gravity.ramp_time)},
      {"init.mode",
       [](Config& c, const toml::node& n, const std::string& w) {
         c.init.mode = as_enum<InitMode>(
             n, w, {{"random", InitMode::random}, {"file", InitMode::file}, {"crystal", InitMode::crystal}});
       }},
      {"init.seed",
       [](Config& c, const toml::node& n, const std::string& w) {
         const auto v = as_int(n, w);
         if (v < 0) fail(w, "seed must be >= 0");
         c.init.seed = static_cast<std::uint64_t>(v);
       }},
      {"init.speed", NUM(init.speed)},
      {"init.from", [](Config& c, const toml::node& n, const std::string& w) { c.init.from = as_string(n, w); }},
      {"init.frame", INT(init.frame)},
      {"init.lattice",
       [](Config& c, const toml::node& n, const std::string& w) {
         c.init.lattice = as_enum<Lattice>(n, w, {{"fcc", Lattice::fcc}, {"hcp", Lattice::hcp}});
       }},
      {"init.crystal_fraction", NUM(init.crystal_fraction)},
      {"run.dt", NUM(run.dt)},
      {"run.steps", INT(run.steps)},
      {"neighbor.skin", NUM(neighbor.skin)},
      {"output.snapshot_every", INT(output.snapshot_every)},
      {"output.thermo_every", INT(output.thermo_every)},
      {"output.checkpoint_every", INT(output.checkpoint_every)},
      {"output.velocities", BOOL(output.velocities)},
      {"output.double_precision", BOOL(output.double_precision)},
  };
  return s;
}
#undef NUM
#undef INT
#undef BOOL

void apply_table(Config& c, const toml::table& root, const std::string& source) {
  for (auto&& [section, node] : root) {
    const std::string sec(section.str());
    const toml::table* t = node.as_table();
    if (!t) fail(source + ": " + sec, "expected a [" + sec + "] table of keys");
    if (sec == "system" && t->contains("filling_fraction") && t->contains("n_particles"))
      fail(source + ": system", "give filling_fraction or n_particles, not both");
    for (auto&& [key, value] : *t) {
      const std::string name = sec + "." + std::string(key.str());
      auto it = setters().find(name);
      if (it == setters().end()) fail(source + ": " + name, "unknown key");
      it->second(c, value, source + ": " + name);
    }
  }
}

// "drive.amplitude=0.5" -> TOML; bare words (model=off) are taken as strings.
void apply_override(Config& c, const std::string& assignment) {
  const auto eq = assignment.find('=');
  const auto dot = assignment.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq)
    fail("--set " + assignment, "expected section.key=value");
  const std::string sec = assignment.substr(0, dot), key = assignment.substr(dot + 1, eq - dot - 1),
                    value = assignment.substr(eq + 1);
  const std::string where = "--set " + sec + "." + key;
  if (!setters().count(sec + "." + key)) fail(where, "unknown key");
  toml::table t;
  try {
    t = toml::parse("[" + sec + "]\n" + key + " = " + value + "\n");
  } catch (const toml::parse_error&) {
    try {
      t = toml::parse("[" + sec + "]\n" + key + " = \"" + value + "\"\n");
    } catch (const toml::parse_error& e) {
      fail(where, std::string("cannot parse value: ") + std::string(e.description()));
    }
  }
  apply_table(c, t, "--set");
}

}  // namespace

const char* to_string(VdwModel m) {
  switch (m) {
    case VdwModel::shifted: return "shifted";
    case VdwModel::original: return "original";
    case VdwModel::off: return "off";
  }
  return "?";
}
const char* to_string(InitMode m) {
  switch (m) {
    case InitMode::random: return "random";
    case InitMode::file: return "file";
    case InitMode::crystal: return "crystal";
  }
  return "?";
}
const char* to_string(Lattice l) { return l == Lattice::fcc ? "fcc" : "hcp"; }

Config parse_config(const std::string& text, const std::string& source,
                    const std::vector<std::string>& overrides) {
  Config c;
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << "line " << e.source().begin.line << ": " << e.description();
    fail(source, msg.str());
  }
  apply_table(c, root, source);
  for (const auto& o : overrides) apply_override(c, o);
  validate(c, source);
  return c;
}

Config load_config(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) fail(path, "cannot open configuration file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_config(ss.str(), path, overrides);
}

void validate(const Config& c, const std::string& src) {
  auto need = [&](bool ok, const char* key, const std::string& why) {
    if (!ok) fail(src + ": " + key, why);
  };
  need(c.particles.diameter > 0, "particles.diameter", "must be > 0 (m)");
  need(c.particles.density > 0, "particles.density", "must be > 0 (kg/m^3)");
  need(c.contact.stiffness > 0, "contact.stiffness", "must be > 0 (N/m)");
  need(c.contact.restitution > 0 && c.contact.restitution <= 1, "contact.restitution",
       "must lie in (0, 1]");
  if (c.contact.wall_restitution)
    need(*c.contact.wall_restitution > 0 && *c.contact.wall_restitution <= 1,
         "contact.wall_restitution", "must lie in (0, 1]");
  need(c.vdw.hamaker >= 0, "vdw.hamaker", "must be >= 0 (J)");
  need(c.vdw.h0 > 0, "vdw.h0", "must be > 0 (m)");
  if (c.vdw.range) {
    need(*c.vdw.range > c.vdw.h0, "vdw.range", "must exceed vdw.h0");
    need(*c.vdw.range <= c.particles.diameter, "vdw.range", "must not exceed one diameter");
  }
  need(c.vdw.shift_c > 0, "vdw.shift_c", "must be > 0");
  need(c.box.lz > 1, "box.lz", "wall gap must exceed one diameter");
  const double range_d = c.vdw.range.value_or(0.25 * c.particles.diameter) / c.particles.diameter;
  const double reach = 1 + range_d + c.neighbor.skin;
  need(c.box.lx > 2 * reach, "box.lx", "must exceed twice the interaction range plus skin");
  need(c.box.ly > 2 * reach, "box.ly", "must exceed twice the interaction range plus skin");
  need(c.drive.amplitude >= 0, "drive.amplitude", "must be >= 0 (units of d)");
  need(c.drive.frequency >= 0, "drive.frequency", "must be >= 0 (Hz)");
  need(c.gravity.ramp_time >= 0, "gravity.ramp_time", "must be >= 0 (s)");
  need(std::isfinite(c.gravity.g), "gravity.g", "must be finite");
  need(c.neighbor.skin > 0 && c.neighbor.skin < 1, "neighbor.skin", "must lie in (0, 1) diameters");
  need(c.run.dt > 0, "run.dt", "must be > 0 (s)");
  need(c.run.steps >= 0, "run.steps", "must be >= 0");
  need(c.output.snapshot_every >= 0, "output.snapshot_every", "must be >= 0 (0: no frames)");
  need(c.output.thermo_every > 0, "output.thermo_every", "must be > 0");
  need(c.output.checkpoint_every >= 0, "output.checkpoint_every", "must be >= 0 (0: at the end only)");
  need(c.init.crystal_fraction > 0 && c.init.crystal_fraction <= 1, "init.crystal_fraction",
       "must lie in (0, 1]");
  if (c.init.speed) need(*c.init.speed >= 0, "init.speed", "must be >= 0 (m/s)");
  if (c.init.mode == InitMode::file) need(!c.init.from.empty(), "init.from", "mode \"file\" needs a file");

  const double vol_d3 = c.box.lx * c.box.ly * c.box.lz;
  const double per_particle = M_PI / 6;
  double phi = 0;
  if (c.system.n_particles) {
    need(*c.system.n_particles > 0, "system.n_particles", "must be > 0");
    phi = *c.system.n_particles * per_particle / vol_d3;
  } else if (c.system.filling_fraction) {
    need(*c.system.filling_fraction > 0, "system.filling_fraction", "must be > 0");
    phi = *c.system.filling_fraction;
  } else if (c.init.mode != InitMode::file) {
    fail(src + ": system", "give filling_fraction or n_particles");
  }
  const char* key = c.system.n_particles ? "system.n_particles" : "system.filling_fraction";
  need(phi <= 0.7405, key, "filling fraction " + std::to_string(phi) +
                               " cannot be packed (densest packing is 0.7405)");
  if (c.init.mode == InitMode::random)
    need(phi <= 0.35, key,
         "filling fraction " + std::to_string(phi) +
             " is beyond what random sequential placement reaches (about 0.38); use init.mode = "
             "\"crystal\" or \"file\"");

  const Params p = derive(c);
  char why[160];
  std::snprintf(why, sizeof why, "dt = %g s gives only %.1f steps per collision (t_c = %.4g s); at most t_c/10 allowed",
                c.run.dt, p.steps_per_collision, p.t_contact);
  need(p.steps_per_collision >= 10, "run.dt", why);
}

std::string to_toml(const Config& c) {
  toml::table t;
  auto sec = [&](const char* name) -> toml::table& {
    t.insert_or_assign(name, toml::table{});
    return *t[name].as_table();
  };
  auto& p = sec("particles");
  p.insert("diameter", c.particles.diameter);
  p.insert("density", c.particles.density);
  auto& k = sec("contact");
  k.insert("stiffness", c.contact.stiffness);
  k.insert("restitution", c.contact.restitution);
  if (c.contact.wall_restitution) k.insert("wall_restitution", *c.contact.wall_restitution);
  auto& v = sec("vdw");
  v.insert("model", to_string(c.vdw.model));
  v.insert("hamaker", c.vdw.hamaker);
  v.insert("range", c.vdw.range.value_or(0.25 * c.particles.diameter));
  v.insert("h0", c.vdw.h0);
  v.insert("shift_c", c.vdw.shift_c);
  auto& b = sec("box");
  b.insert("lx", c.box.lx);
  b.insert("ly", c.box.ly);
  b.insert("lz", c.box.lz);
  auto& d = sec("drive");
  d.insert("amplitude", c.drive.amplitude);
  d.insert("frequency", c.drive.frequency);
  auto& s = sec("system");
  if (c.system.n_particles) s.insert("n_particles", *c.system.n_particles);
  if (c.system.filling_fraction) s.insert("filling_fraction", *c.system.filling_fraction);
  auto& g = sec("gravity");
  g.insert("g", c.gravity.g);
  g.insert("ramp_time", c.gravity.ramp_time);
  auto& i = sec("init");
  i.insert("mode", to_string(c.init.mode));
  i.insert("seed", static_cast<std::int64_t>(c.init.seed));
  if (c.init.speed) i.insert("speed", *c.init.speed);
  if (!c.init.from.empty()) i.insert("from", c.init.from);
  i.insert("frame", c.init.frame);
  i.insert("lattice", to_string(c.init.lattice));
  i.insert("crystal_fraction", c.init.crystal_fraction);
  auto& r = sec("run");
  r.insert("dt", c.run.dt);
  r.insert("steps", c.run.steps);
  auto& n = sec("neighbor");
  n.insert("skin", c.neighbor.skin);
  auto& o = sec("output");
  o.insert("snapshot_every", c.output.snapshot_every);
  o.insert("thermo_every", c.output.thermo_every);
  o.insert("checkpoint_every", c.output.checkpoint_every);
  o.insert("velocities", c.output.velocities);
  o.insert("double_precision", c.output.double_precision);
  std::ostringstream out;
  out << t << "\n";
  return out.str();
}

std::vector<std::string> differing_keys(const Config& a, const Config& b) {
  const toml::table ta = toml::parse(to_toml(a)), tb = toml::parse(to_toml(b));
  std::vector<std::string> diff;
  auto flatten = [](const toml::table& t) {
    std::map<std::string, std::string> m;
    for (auto&& [sec, node] : t)
      for (auto&& [key, value] : *node.as_table()) {
        std::ostringstream s;
        value.visit([&](auto&& v) { s << v; });
        m[std::string(sec.str()) + "." + std::string(key.str())] = s.str();
      }
    return m;
  };
  const auto fa = flatten(ta), fb = flatten(tb);
  for (const auto& [key, value] : fa) {
    auto it = fb.find(key);
    if (it == fb.end() || it->second != value) diff.push_back(key);
  }
  for (const auto& [key, value] : fb)
    if (!fa.count(key)) diff.push_back(key);
  return diff;
}

}  // namespace granvdw
