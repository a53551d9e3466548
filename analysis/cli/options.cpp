#include "options.hpp"

#include <cmath>
#include <cstdlib>

#include "granvdw/error.hpp"
#include "granvdw/h5md_reader.hpp"
#include "granvdw/usage.hpp"

namespace granvdw {

void add_input_options(CLI::App& command, InputOptions& o) {
  command.add_option("input", o.path, "H5MD trajectory (ours or any H5MD 1.1 file)")->required();
  command
      .add_option("--frames", o.frames, "frames to analyse: a Python index or slice (5, -1, -20:, 0:100:10)")
      ->capture_default_str();
  command.add_option("--diameter", o.diameter,
                     "particle diameter when the file has no /parameters, in metres or with a unit "
                     "(70e-6, 70um); overrides the file's value");
  add_positive_option(command, "--rc", o.settings.rc, "neighbour cut-off r_c in units of the diameter");
  command.add_option("--dc", o.settings.d_c, "connection threshold d_c on d_6(i, j)")
      ->capture_default_str()
      ->check(usage::between(-1.0, 1.0));
  command.add_option("--xi-min", o.settings.xi_min, "solid-like when xi >= XI_MIN")
      ->capture_default_str()
      ->check(usage::non_negative());
  command.add_option("--threads", o.threads, "OpenMP threads (default: all cores)")
      ->check(usage::thread_count());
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

}  // namespace granvdw
