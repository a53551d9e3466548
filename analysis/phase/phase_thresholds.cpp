#include "phase/phase_thresholds.hpp"

#include <toml++/toml.h>
#include <cmath>

#include "granvdw/error.hpp"
#include "io/number_format.hpp"

namespace granvdw {
namespace {

// One entry per threshold: the name users write and the field it sets.
struct Field {
  const char* name;
  double PhaseThresholds::*real = nullptr;
  int PhaseThresholds::*integer = nullptr;
};

const std::vector<Field>& fields() {
  static const std::vector<Field> f = {
      {"phi_dense", &PhaseThresholds::phi_dense},
      {"aggregate_min", nullptr, &PhaseThresholds::aggregate_min},
      {"q6_fcc_hcp", &PhaseThresholds::q6_fcc_hcp},
      {"q6_peak_window", &PhaseThresholds::q6_peak_window},
      {"q6_peak_weight_min", &PhaseThresholds::q6_peak_weight_min},
      {"z_crystal", nullptr, &PhaseThresholds::z_crystal},
      {"rdf_max", &PhaseThresholds::rdf_max},
      {"rdf_min_search", &PhaseThresholds::rdf_min_search},
      {"shell_g_max", &PhaseThresholds::shell_g_max},
      {"swing_min", &PhaseThresholds::swing_min},
      {"plug_concentration_min", &PhaseThresholds::plug_concentration_min},
      {"profile_modes", nullptr, &PhaseThresholds::profile_modes},
      {"wave_peak", &PhaseThresholds::wave_peak},
      {"gas_phi_min", &PhaseThresholds::gas_phi_min},
      {"free_fraction_min", &PhaseThresholds::free_fraction_min},
      {"contact_z_min", &PhaseThresholds::contact_z_min},
      {"dense_min", &PhaseThresholds::dense_min},
      {"aggregate_share_min", &PhaseThresholds::aggregate_share_min},
      {"packed_phi_min", &PhaseThresholds::packed_phi_min},
      {"q6_sharp_min", &PhaseThresholds::q6_sharp_min},
      {"crystal_phi_min", &PhaseThresholds::crystal_phi_min},
      {"z12_min", &PhaseThresholds::z12_min},
      {"x_amplitude_min", &PhaseThresholds::x_amplitude_min},
      {"noise_factor", &PhaseThresholds::noise_factor},
      {"liquid_dense_min", &PhaseThresholds::liquid_dense_min},
      {"liquid_gr_peak_min", &PhaseThresholds::liquid_gr_peak_min},
      {"liquid_z_width_min", &PhaseThresholds::liquid_z_width_min},
      {"wave_amplitude_min", &PhaseThresholds::wave_amplitude_min},
      {"wave_frames_min", &PhaseThresholds::wave_frames_min},
      {"swings_min", nullptr, &PhaseThresholds::swings_min},
  };
  return f;
}

const Field& field(const std::string& name, const std::string& where) {
  for (const Field& f : fields())
    if (name == f.name) return f;
  fail(where, "unknown threshold \"" + name + "\" (docs/phases.md lists them)");
}

// Every threshold is a positive quantity; the margins divide by them.
void set(PhaseThresholds& t, const Field& f, double v, const std::string& where) {
  if (!(std::isfinite(v) && v > 0)) fail(where, "a threshold must be a positive number");
  if (f.real) {
    t.*f.real = v;
  } else {
    if (std::floor(v) != v || v > 1e6) fail(where, "expected a positive integer");
    t.*f.integer = static_cast<int>(v);
  }
}

}  // namespace

std::vector<std::pair<std::string, double>> threshold_values(const PhaseThresholds& t) {
  std::vector<std::pair<std::string, double>> v;
  for (const Field& f : fields()) v.emplace_back(f.name, f.real ? t.*f.real : static_cast<double>(t.*f.integer));
  return v;
}

PhaseThresholds load_thresholds(const std::string& path, PhaseThresholds t) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    fail(path, std::string(e.description()));
  }
  for (const auto& [key, node] : root) {
    const std::string name(key.str()), where = path + ": " + name;
    const Field& f = field(name, path);
    if (auto v = node.value_exact<double>())
      set(t, f, *v, where);
    else if (auto i = node.value_exact<std::int64_t>())
      set(t, f, static_cast<double>(*i), where);
    else
      fail(where, "expected a number");
  }
  return t;
}

void apply_thresholds(PhaseThresholds& t, const std::vector<std::string>& assignments) {
  for (const std::string& a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos) fail("--threshold " + a, "expected name=value");
    const std::string name = a.substr(0, eq), value = a.substr(eq + 1);
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != value.size()) fail("--threshold " + a, "\"" + value + "\" is not a number");
    set(t, field(name, "--threshold " + a), v, "--threshold " + a);
  }
}

std::string to_toml(const PhaseThresholds& t) {
  std::string out;
  for (const Field& f : fields()) {
    out += f.name;
    out += " = ";
    if (f.real) {
      io::append_real(out, t.*f.real);
      // TOML needs a decimal point or exponent for a float.
      if (out.find_first_of(".eE", out.rfind('=')) == std::string::npos) out += ".0";
    } else {
      io::append_integer(out, t.*f.integer);
    }
    out += '\n';
  }
  return out;
}

}  // namespace granvdw
