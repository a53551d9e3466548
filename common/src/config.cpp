#include "granvdw/config.hpp"

#include <toml++/toml.h>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <sstream>

#include "granvdw/error.hpp"
#include "granvdw/params.hpp"
#include "granvdw/vdw.hpp"

namespace granvdw {
namespace {

// Where each key's value came from, for messages: the file's path or the
// "--set key=value" that gave it. Keys absent here kept their defaults.
using Origins = std::map<std::string, std::string>;

using Setter = std::function<void(Config&, const toml::node&, const std::string& where)>;

std::string shown(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

double as_double(const toml::node& n, const std::string& where) {
  std::optional<double> v = n.value_exact<double>();
  if (auto i = n.value_exact<std::int64_t>()) v = static_cast<double>(*i);
  if (!v) fail(where, "expected a number");
  // inf and nan are TOML floats, but no key of ours means anything by them.
  if (!std::isfinite(*v)) fail(where, "must be a finite number, not " + shown(*v));
  return *v;
}
std::int64_t as_int(const toml::node& n, const std::string& where) {
  if (auto v = n.value_exact<std::int64_t>()) return *v;
  if (auto v = n.value_exact<double>()) {  // accept 1e8 for a step count
    if (std::isfinite(*v) && std::floor(*v) == *v && std::fabs(*v) < 9e18) return static_cast<std::int64_t>(*v);
    if (std::isfinite(*v) && std::floor(*v) == *v) fail(where, shown(*v) + " is beyond the 64-bit integer range");
  }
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
E as_enum(const toml::node& n, const std::string& where, std::initializer_list<std::pair<const char*, E>> choices) {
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
      {"contact.damping_mass",
       [](Config& c, const toml::node& n, const std::string& w) {
         c.contact.damping_mass =
             as_enum<DampingMass>(n, w, {{"reduced", DampingMass::reduced}, {"particle", DampingMass::particle}});
       }},
      {"vdw.model",
       [](Config& c, const toml::node& n, const std::string& w) {
         c.vdw.model = as_enum<VdwModel>(
             n, w, {{"shifted", VdwModel::shifted}, {"original", VdwModel::original}, {"off", VdwModel::off}});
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

void apply_table(Config& c, const toml::table& root, const std::string& source, Origins& origins) {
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
      origins[name] = source;
    }
  }
}

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t"), last = s.find_last_not_of(" \t");
  return first == std::string::npos ? "" : s.substr(first, last - first + 1);
}

// The text as one printable line: control characters as \n, \x01, ...
std::string printable(const std::string& s) {
  std::string out;
  for (unsigned char ch : s) {
    if (ch == '\n')
      out += "\\n";
    else if (ch == '\r')
      out += "\\r";
    else if (ch == '\t')
      out += "\\t";
    else if (ch < 0x20 || ch == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", ch);
      out += buf;
    } else
      out += static_cast<char>(ch);
  }
  return out;
}

// "drive.amplitude=0.5": one key, one value. The value is parsed as a TOML
// value on its own (never spliced into a document, where a newline could add
// keys); text that is no TOML value (model=off, from=run.h5) is a string.
void apply_override(Config& c, const std::string& assignment, Origins& origins) {
  const std::string where = "--set " + printable(assignment);
  for (unsigned char ch : assignment)
    if (ch < 0x20 || ch == 0x7f)
      fail(where, "contains a control character (a newline?); one --set gives one key one value");
  const auto eq = assignment.find('=');
  const auto dot = assignment.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq) fail(where, "expected section.key=value");
  const std::string name = trimmed(assignment.substr(0, eq)), value = trimmed(assignment.substr(eq + 1));
  auto it = setters().find(name);
  if (it == setters().end()) fail(where + ": " + name, "unknown key");
  std::optional<toml::table> doc;
  try {
    doc = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
  }
  if (doc && doc->size() == 1 && doc->contains("v")) {
    it->second(c, *doc->get("v"), where + ": " + name);
  } else {
    // A number TOML refuses is one out of range (1e400, 2^64), not a word.
    std::string digits = value;
    std::erase(digits, '_');
    char* end = nullptr;
    errno = 0;
    std::strtod(digits.c_str(), &end);
    const bool whole = !digits.empty() && end == digits.c_str() + digits.size();
    const bool integer = digits.find_first_not_of("+-0123456789") == std::string::npos;
    if (whole && (errno == ERANGE || integer)) fail(where + ": " + name, value + " is out of range");
    it->second(c, toml::value<std::string>(value), where + ": " + name);
  }
  origins[name] = where;
}

// Checks of a whole configuration. A message starts with where the value at
// fault came from (the file, or the --set that gave it), then the key.
class Checker {
 public:
  Checker(const std::string& source, const Origins& origins) : source_(source), origins_(origins) {}

  std::string origin(const std::string& key) const {
    auto it = origins_.find(key);
    return it == origins_.end() ? source_ : it->second;
  }
  void need(bool ok, const std::string& key, const std::string& why) const {
    if (!ok) fail(origin(key) + ": " + key, why);
  }
  // lo <= v <= hi (nan fails too).
  void within(const std::string& key, double v, double lo, double hi, const std::string& unit) const {
    need(v >= lo && v <= hi, key,
         "must lie in [" + shown(lo) + ", " + shown(hi) + "]" + (unit.empty() ? "" : " " + unit) + ", not " + shown(v));
  }
  // Which key to blame for a limit that several keys set together: the one
  // the user touched last (a --set over the file over a default); ties go
  // to `first`, the key the limit is usually about.
  std::string culprit(const std::string& first, std::initializer_list<const char*> others) const {
    std::string best = first;
    for (const char* k : others)
      if (rank(k) > rank(best)) best = k;
    return best;
  }

 private:
  int rank(const std::string& key) const {
    auto it = origins_.find(key);
    if (it == origins_.end()) return 0;
    return it->second.rfind("--set ", 0) == 0 ? 2 : 1;
  }
  const std::string& source_;
  const Origins& origins_;
};

// Limits beyond which derived quantities overflow or the model stops making
// sense (README, Configuration). They are far outside any granular material.
constexpr double kMaxParticles = 1e8;  // 32-bit neighbour-list offsets
constexpr double kMaxBox = 1e6;        // d, per edge

// Each key within its own range, and the few limits two keys set together.
void check_ranges(const Config& c, const Checker& k) {
  const double d = c.particles.diameter;
  k.within("particles.diameter", d, 1e-9, 1, "m");
  k.within("particles.density", c.particles.density, 1, 1e5, "kg/m^3");
  k.need(c.contact.stiffness > 0 && c.contact.stiffness <= 1e9, "contact.stiffness",
         "must be > 0 and at most 1e9 N/m, not " + shown(c.contact.stiffness));
  k.need(c.contact.restitution > 0 && c.contact.restitution <= 1, "contact.restitution",
         "must lie in (0, 1], not " + shown(c.contact.restitution));
  if (c.contact.wall_restitution)
    k.need(*c.contact.wall_restitution > 0 && *c.contact.wall_restitution <= 1, "contact.wall_restitution",
           "must lie in (0, 1], not " + shown(*c.contact.wall_restitution));
  k.within("vdw.hamaker", c.vdw.hamaker, 0, 1e-17, "J (materials: 1e-21 to 1e-18 J)");
  if (c.vdw.range)
    k.need(*c.vdw.range > 0 && *c.vdw.range <= d, "vdw.range",
           "must lie in (0, particles.diameter = " + shown(d) + " m], not " + shown(*c.vdw.range));
  const double h_cut = c.vdw.range.value_or(0.25 * d);
  k.within("vdw.h0", c.vdw.h0, 1e-12, 1, "m");
  // U0 = H d/24 (2/h0 - 1/h_cut) is a well only while h0 < h_cut.
  {
    const std::string key = k.culprit("vdw.h0", {"vdw.range"});
    k.need(c.vdw.h0 < h_cut, key,
           (key == "vdw.h0" ? shown(c.vdw.h0) + " m must be below the vdW range vdw.range = " + shown(h_cut) + " m"
                            : shown(h_cut) + " m must exceed vdw.h0 = " + shown(c.vdw.h0) + " m") +
               " (vdw.range is d/4 unless given): otherwise the well depth U0 is not positive");
  }
  k.within("vdw.shift_c", c.vdw.shift_c, 1e-2, 1e4, "");
  k.need(c.box.lz > 1, "box.lz", "wall gap must exceed one diameter, not " + shown(c.box.lz));
  k.need(c.box.lz <= kMaxBox, "box.lz", "must be at most " + shown(kMaxBox) + " d, not " + shown(c.box.lz));
  const double reach = 1 + h_cut / d + c.neighbor.skin;
  for (const auto& [key, l] : {std::pair{"box.lx", c.box.lx}, std::pair{"box.ly", c.box.ly}}) {
    k.need(l > 2 * reach, key,
           "must exceed twice the interaction range plus skin (" + shown(2 * reach) + " d), not " + shown(l));
    k.need(l <= kMaxBox, key, "must be at most " + shown(kMaxBox) + " d, not " + shown(l));
  }
  k.within("drive.amplitude", c.drive.amplitude, 0, 100, "(units of d)");
  k.need(c.drive.frequency >= 0, "drive.frequency", "must be >= 0 (Hz), not " + shown(c.drive.frequency));
  k.need(c.gravity.ramp_time >= 0, "gravity.ramp_time", "must be >= 0 (s)");
  k.need(std::isfinite(c.gravity.g), "gravity.g", "must be finite");
  k.need(c.neighbor.skin > 0 && c.neighbor.skin < 1, "neighbor.skin", "must lie in (0, 1) diameters");
  k.need(c.run.dt > 0 && std::isfinite(c.run.dt), "run.dt", "must be > 0 (s)");
  k.need(c.run.steps >= 0, "run.steps", "must be >= 0");
  k.need(c.output.snapshot_every >= 0, "output.snapshot_every", "must be >= 0 (0: no frames)");
  k.need(c.output.thermo_every > 0, "output.thermo_every", "must be > 0");
  k.need(c.output.checkpoint_every >= 0, "output.checkpoint_every", "must be >= 0 (0: at the end only)");
  k.need(c.init.crystal_fraction > 0 && c.init.crystal_fraction <= 1, "init.crystal_fraction", "must lie in (0, 1]");
  if (c.init.speed) k.need(*c.init.speed >= 0 && std::isfinite(*c.init.speed), "init.speed", "must be >= 0 (m/s)");
  if (c.init.mode == InitMode::file)
    k.need(!c.init.from.empty(), k.culprit("init.from", {"init.mode"}),
           "mode \"file\" needs init.from, the H5MD file to start from");
}

// N or phi: one of them, a count that fits, a filling fraction that packs.
void check_filling(const Config& c, const Checker& k, const std::string& src) {
  const double vol_d3 = c.box.lx * c.box.ly * c.box.lz;
  const double per_particle = M_PI / 6;
  double phi = 0;
  if (c.system.n_particles) {
    k.need(*c.system.n_particles > 0, "system.n_particles", "must be > 0");
    k.need(*c.system.n_particles <= kMaxParticles, "system.n_particles",
           "at most " + shown(kMaxParticles) + " particles");
    phi = *c.system.n_particles * per_particle / vol_d3;
  } else if (c.system.filling_fraction) {
    const double f = *c.system.filling_fraction;
    k.need(f > 0, "system.filling_fraction", "must be > 0");
    phi = f;
    const double n = f * vol_d3 / per_particle;
    const std::string box = " in the " + shown(c.box.lx) + " x " + shown(c.box.ly) + " x " + shown(c.box.lz) +
                            " d box (box.lx, box.ly, box.lz)";
    if (c.init.mode != InitMode::file) {  // else N is the file's
      k.need(n <= kMaxParticles, "system.filling_fraction",
             "gives " + shown(n) + " particles" + box + "; at most " + shown(kMaxParticles));
      k.need(std::llround(n) >= 1, "system.filling_fraction", "gives N = 0 particles" + box);
    }
  } else if (c.init.mode != InitMode::file) {
    fail(src + ": system", "give filling_fraction or n_particles");
  }
  const char* nkey = c.system.n_particles ? "system.n_particles" : "system.filling_fraction";
  k.need(phi <= 0.7405, nkey,
         "filling fraction " + std::to_string(phi) + " cannot be packed (densest packing is 0.7405)");
  if (c.init.mode == InitMode::random)
    k.need(phi <= 0.35, nkey,
           "filling fraction " + std::to_string(phi) +
               " is beyond what random sequential placement reaches (about 0.38); use init.mode = "
               "\"crystal\" or \"file\"");
}

// Derived quantities, each blamed on the key touched last among those that set it:
// the collision time against the step, the well depth.
Params check_derived(const Config& c, const Checker& k) {
  const Params p = derive(c);
  const auto tc_keys = {"contact.stiffness", "particles.density", "particles.diameter", "contact.restitution"};
  k.need(std::isfinite(p.contact.t_contact) && p.contact.t_contact > 0, k.culprit("contact.restitution", tc_keys),
         "gives no finite collision time t_c (" + shown(p.contact.t_contact) + " s)");
  {
    const std::string key = k.culprit("run.dt", tc_keys);
    char why[240];
    if (key == "run.dt")
      std::snprintf(why, sizeof why,
                    "dt = %g s gives only %.1f steps per collision (t_c = %.4g s); at most t_c/10 allowed", c.run.dt,
                    p.run.steps_per_collision, p.contact.t_contact);
    else
      std::snprintf(why, sizeof why,
                    "gives a collision time t_c = %.4g s, only %.1f steps of run.dt = %g s; at least 10 needed "
                    "(lower run.dt to %.3g s or below)",
                    p.contact.t_contact, p.run.steps_per_collision, c.run.dt, p.contact.t_contact / 10);
    k.need(p.run.steps_per_collision >= 10, key, why);
  }
  if (p.vdw.hamaker > 0)
    k.need(std::isfinite(p.vdw.U0) && p.vdw.U0 > 0 && std::isfinite(p.vdw.A_s) && p.vdw.A_s > 0,
           k.culprit("vdw.hamaker", {"vdw.h0", "vdw.range", "vdw.shift_c"}),
           "gives a well depth U0 = " + shown(p.vdw.U0) + " J and A_s = " + shown(p.vdw.A_s) +
               " J m: both must be finite and positive");
  return p;
}

// Speeds and forces against the contact spring, and the drive period against the step.
void check_stiffness(const Config& c, const Params& p, const Checker& k) {
  // A speed v compresses a contact by about v sqrt(m/k); beyond d/2 spheres
  // pass through each other and through the walls.
  const double softness = std::sqrt(p.particles.m / p.contact.k);
  const auto body_keys = {"contact.stiffness", "particles.density", "particles.diameter"};
  {
    const double v = p.drive.amplitude * p.drive.omega;
    const std::string key = k.culprit(k.culprit("drive.amplitude", {"drive.frequency"}), body_keys);
    char why[240];
    std::snprintf(why, sizeof why,
                  "the wall speed A 2 pi f = %g m/s would compress a contact by %.3g d (v sqrt(m/k)); at most 0.5 d "
                  "before spheres pass through each other",
                  v, v * softness / p.particles.d);
    k.need(v * softness <= 0.5 * p.particles.d, key, why);
  }
  if (c.init.speed) {
    const double v = *c.init.speed;
    char why[240];
    std::snprintf(why, sizeof why,
                  "%g m/s would compress a contact by %.3g d (v sqrt(m/k)); at most 0.5 d before spheres pass "
                  "through each other",
                  v, v * softness / p.particles.d);
    k.need(v * softness <= 0.5 * p.particles.d, k.culprit("init.speed", body_keys), why);
  }
  if (c.drive.frequency > 0) {
    const double steps = 1 / (c.drive.frequency * c.run.dt);
    char why[200];
    std::snprintf(why, sizeof why, "the drive period 1/f = %g s spans only %.3g steps of run.dt = %g s; at least 100",
                  1 / c.drive.frequency, steps, c.run.dt);
    k.need(steps >= 100, k.culprit("drive.frequency", {"run.dt"}), why);
  }
  {  // a sphere falling across the gap
    const double v = std::sqrt(2 * std::fabs(p.gravity.g) * p.slab.L);
    char why[240];
    std::snprintf(why, sizeof why,
                  "g = %g m/s^2 gives a sphere falling across the wall gap %g m/s, which would compress the wall "
                  "contact by %.3g d (v sqrt(m/k)); at most 0.5 d",
                  p.gravity.g, v, v * softness / p.particles.d);
    k.need(v * softness <= 0.5 * p.particles.d, k.culprit(k.culprit("gravity.g", {"box.lz"}), body_keys), why);
  }
  if (p.vdw.hamaker > 0) {  // the attraction at contact against the spring
    const double d = p.particles.d, f = Vdw(p.vdw, d).force(0);
    char why[240];
    std::snprintf(why, sizeof why,
                  "gives a vdW force at contact of %g N, which the contact spring balances only at an overlap of "
                  "%.3g d (F/k); at most 1 d before centres cross",
                  f, f / p.contact.k / d);
    k.need(f / p.contact.k <= d, k.culprit("vdw.hamaker", {"vdw.h0", "vdw.shift_c", "vdw.model", "contact.stiffness"}),
           why);
  }
}

void check(const Config& c, const std::string& src, const Origins& origins) {
  const Checker k(src, origins);
  check_ranges(c, k);
  check_filling(c, k, src);
  check_stiffness(c, check_derived(c, k), k);
}

}  // namespace

const char* to_string(VdwModel m) {
  switch (m) {
    case VdwModel::shifted:
      return "shifted";
    case VdwModel::original:
      return "original";
    case VdwModel::off:
      return "off";
  }
  return "?";
}
const char* to_string(InitMode m) {
  switch (m) {
    case InitMode::random:
      return "random";
    case InitMode::file:
      return "file";
    case InitMode::crystal:
      return "crystal";
  }
  return "?";
}
const char* to_string(Lattice l) { return l == Lattice::fcc ? "fcc" : "hcp"; }
const char* to_string(DampingMass m) { return m == DampingMass::reduced ? "reduced" : "particle"; }

Config parse_config(const std::string& text, const std::string& source, const std::vector<std::string>& overrides) {
  Config c;
  Origins origins;
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << "line " << e.source().begin.line << ": " << e.description();
    fail(source, msg.str());
  }
  apply_table(c, root, source, origins);
  for (const auto& o : overrides) apply_override(c, o, origins);
  check(c, source, origins);
  return c;
}

Config load_config(const std::string& path, const std::vector<std::string>& overrides) {
  // A configuration is a few kB; a cap keeps /dev/zero or a trajectory given
  // by mistake from being read into memory whole.
  constexpr std::size_t kMaxBytes = 1 << 20;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail(path, "is a directory, not a configuration file");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, std::string("cannot open configuration file: ") + std::strerror(errno ? errno : ENOENT));
  std::string text(kMaxBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) fail(path, "cannot read configuration file");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxBytes) fail(path, "is larger than 1 MiB: not a configuration file");
  return parse_config(text, path, overrides);
}

void validate(const Config& c, const std::string& src) { check(c, src, {}); }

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
  k.insert("damping_mass", to_string(c.contact.damping_mass));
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
