// granvdw-analyze predict: the energy-scale map ln(T_g / U_vdw) over (A/d,
// phi) of a configuration (thesis 3.3, fig. 3.5; docs/model.md section 6), to
// choose where to simulate.
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "commands.hpp"
#include "granvdw/config.hpp"
#include "granvdw/error.hpp"
#include "granvdw/output_file.hpp"
#include "granvdw/params.hpp"
#include "io/text_writer.hpp"
#include "phase/energy_scale.hpp"

namespace granvdw {
namespace {

struct PredictCommand {
  std::string config, output;
  std::vector<std::string> overrides;
  std::string amplitudes = "0.05:0.8:76", fillings = "0.02:0.3:57";
};

// "lo:hi:n": n evenly spaced values from lo to hi inclusive.
std::vector<double> parse_range(const std::string& spec, const std::string& where) {
  double lo = 0, hi = 0;
  int n = 0;
  char tail = 0;
  if (std::sscanf(spec.c_str(), "%lf:%lf:%d%c", &lo, &hi, &n, &tail) != 3 || n < 1 || !(lo <= hi))
    fail(where, "\"" + spec + "\" is not LO:HI:N with LO <= HI and N >= 1");
  std::vector<double> v(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = n == 1 ? lo : lo + (hi - lo) * i / (n - 1);
  return v;
}

void run_predict(const PredictCommand& o) {
  io::protect_input(o.config);
  const Config c = load_config(o.config, o.overrides);
  const Params p = derive(c);
  EnergyScaleMap map;
  map.compute(p, parse_range(o.amplitudes, "--amplitudes"), parse_range(o.fillings, "--fillings"));
  const auto& a = map.amplitudes();
  const auto& phi = map.fillings();

  io::TextWriter csv(o.output, ',');
  csv.line("A_d,phi,T_g,U_vdw,ln_ratio");
  csv.set_columns(5);
  for (std::size_t j = 0; j < phi.size(); ++j)
    for (std::size_t i = 0; i < a.size(); ++i) {
      csv.real(a[i]);
      csv.real(phi[j]);
      csv.real(granular_temperature(p, a[i], phi[j]));
      csv.real(map.well_depth());
      csv.real(map.ln_ratio(i, j));
      csv.end_row();
    }
  csv.close();

  // T_g grows as A^2, so |ln(T_g/U)| <= 1 spans A_1 e^-1/2 to A_1 e^1/2
  // around the A_1 where T_g = U_vdw.
  std::printf("U_vdw = %.4g J (well depth), eps = %g, L = %g d, f = %g Hz; map written to %s\n", map.well_depth(),
              p.contact.eps_pair, p.slab.L / p.particles.d, p.drive.omega / (2 * std::numbers::pi), o.output.c_str());
  std::printf("where -1 <= ln(T_g/U_vdw) <= 1 (thesis fig. 3.5):\n");
  for (double f : {phi.front(), 0.5 * (phi.front() + phi.back()), phi.back()}) {
    const double a1 = std::sqrt(map.well_depth() / granular_temperature(p, 1.0, f));
    std::printf("  phi = %.3g: A/d from %.3g to %.3g (T_g = U_vdw at %.3g)\n", f, a1 * std::exp(-0.5),
                a1 * std::exp(0.5), a1);
  }
}

}  // namespace

void add_predict_command(CLI::App& app) {
  auto o = std::make_shared<PredictCommand>();
  CLI::App* cmd =
      app.add_subcommand("predict",
                         "energy-scale map ln(T_g/U_vdw) over (A/d, phi) for a configuration (thesis fig. 3.5): where "
                         "cohesion competes with the drive");
  cmd->add_option("config", o->config, "TOML configuration (as for granvdw-sim)")->required();
  cmd->add_option("--set", o->overrides, "override a key: section.key=value (repeatable)")->allow_extra_args(false);
  cmd->add_option("-o,--output", o->output, "CSV of A_d, phi, T_g, U_vdw, ln_ratio")->required();
  cmd->add_option("--amplitudes", o->amplitudes, "A/d grid, LO:HI:N")->capture_default_str();
  cmd->add_option("--fillings", o->fillings, "phi grid, LO:HI:N")->capture_default_str();
  cmd->callback([o] { run_predict(*o); });
}

}  // namespace granvdw
