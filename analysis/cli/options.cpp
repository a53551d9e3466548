#include "options.hpp"

#include <cmath>
#include <cstdlib>

#include "granvdw/error.hpp"
#include "granvdw/h5md_reader.hpp"
#include "granvdw/usage.hpp"

namespace granvdw {

void add_input_options(CLI::App& command, InputOptions& o) {
  command
      .add_option("input", o.path, "trajectory: H5MD (ours or any H5MD 1.1 file) or a LAMMPS text dump (plain or gzip)")
      ->required();
  command.add_option("--frames", o.frames, "frames to analyse: a Python index or slice (5, -1, -20:, 0:100:10)")
      ->capture_default_str();
  command.add_option("--diameter", o.diameter,
                     "particle diameter when the file has no /parameters, in metres or with a unit "
                     "(70e-6, 70um); overrides the file's value. For a file without a length unit (reduced "
                     "units, LAMMPS units lj) the length unit too: lengths are read in diameters (a dump with a "
                     "radius or diameter column: that column becomes this diameter)");
  command.add_option("--group", o.group, "H5MD particles group (default: the file's only one)");
  command
      .add_option("--walls", o.walls,
                  "ZLO,ZHI: the wall planes in the file's length unit, instead of the box bounds in z (or "
                  "/observables/wall_position); a box periodic in z is then accepted")
      ->check(CLI::Validator(
          [](std::string& text) {
            try {
              parse_walls(text, "--walls");
            } catch (const Error& e) {
              return std::string(e.what()).substr(std::string("--walls: ").size());  // CLI11 names the option
            }
            return std::string();
          },
          "ZLO,ZHI"));
  command.add_option("--length-unit", o.length_unit,
                     "length unit of a LAMMPS dump: m, mm, um, nm, Angstrom, or a LAMMPS units style (si, cgs, "
                     "micro, nano, real, metal, electron, lj); default: the dump's ITEM: UNITS, else lj (reduced)");
  add_positive_option(command, "--rc", o.settings.rc, "neighbour cut-off r_c in units of the diameter");
  command.add_option("--dc", o.settings.d_c, "connection threshold d_c on d_6(i, j)")
      ->capture_default_str()
      ->check(usage::between(-1.0, 1.0));
  command.add_option("--xi-min", o.settings.xi_min, "solid-like when xi >= XI_MIN")
      ->capture_default_str()
      ->check(usage::non_negative());
  command.add_option("--threads", o.threads, "OpenMP threads (default: all cores)")->check(usage::thread_count());
  command.add_flag("-q,--quiet", o.quiet, "no progress line and no closing report (warnings stay)");
}

CLI::App* add_trajectory_command(CLI::App& app, const std::string& name, const std::string& description,
                                 InputOptions& input, std::string& output, const std::string& output_help) {
  CLI::App* cmd = app.add_subcommand(name, description);
  add_input_options(*cmd, input);
  cmd->add_option("-o,--output", output, output_help)->required();
  return cmd;
}

double parse_length(const std::string& text, const std::string& where) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  if (end == begin) fail(where, "\"" + text + "\" is not a length");
  std::string unit(end);
  unit.erase(0, unit.find_first_not_of(' '));
  const double length = value * (unit.empty() ? 1.0 : unit_scale(unit, where));
  if (!(length > 0) || !std::isfinite(length)) fail(where, "the length must be positive");
  return length;
}

std::array<double, 2> parse_walls(const std::string& text, const std::string& where) {
  const std::size_t comma = text.find(',');
  std::array<double, 2> w{};
  for (int k = 0; k < 2; ++k) {
    const std::string part = k == 0 ? text.substr(0, comma) : comma == std::string::npos ? "" : text.substr(comma + 1);
    char* end = nullptr;
    w[k] = std::strtod(part.c_str(), &end);
    if (part.empty() || end == part.c_str() || std::string(end).find_first_not_of(' ') != std::string::npos ||
        !std::isfinite(w[k]))
      fail(where, "\"" + text + "\" is not ZLO,ZHI (two numbers in the file's length unit)");
  }
  if (!(w[1] > w[0])) fail(where, "\"" + text + "\": ZLO must be below ZHI");
  return w;
}

}  // namespace granvdw
