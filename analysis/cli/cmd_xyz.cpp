// granvdw-analyze xyz: the selected frames with their per-particle values as
// extended XYZ, which OVITO (and ASE) read with the box and the columns named.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "io/extended_xyz.hpp"
#include "io/number_format.hpp"
#include "io/text_writer.hpp"
#include "options.hpp"
#include "particle_fields.hpp"
#include "trajectory_input.hpp"

namespace granvdw {
namespace {

struct XyzOptions {
  InputOptions input;
  std::string output;
};

std::string number(double v) {
  std::string s;
  io::append_real(s, v);
  return s;
}

void run_xyz(const XyzOptions& o) {
  const TrajectoryInput input(o.input);
  const auto fields = particle_fields();
  // pos takes x, y, z; radius lets OVITO draw the spheres at their size.
  std::vector<io::XyzProperty> properties{{"species", 'S'}, {"pos", 'R', 3}, {"id", 'I'}};
  for (const ParticleField& f : fields.subspan(3)) properties.push_back({io::xyz_name(f.name), f.integer ? 'I' : 'R'});
  properties.push_back({"radius", 'R'});
  const std::string radius = number(input.diameter() / 2);
  // Lengths without a unit in the file stay in that unit (reduced).
  const std::string units = input.reader().reduced_units() ? "reduced" : "SI";

  io::TextWriter xyz(o.output, ' ');
  xyz.set_columns(fields.size() + 3);  // species and id before, radius after
  input.analyse([&](std::size_t index, const Frame& frame, const FrameAnalysis& analysis) {
    xyz.line(std::to_string(frame.size()));
    xyz.line(io::extended_xyz_comment(frame.box, properties,
                                      {{"frame", std::to_string(index)},
                                       {"step", std::to_string(frame.step)},
                                       {"Time", number(frame.time)},
                                       {"units", units}}));
    for (std::size_t i = 0; i < frame.size(); ++i) {
      xyz.text(io::kXyzSpecies);
      for (const ParticleField& f : fields.first(3)) xyz.real(f.value(frame, analysis, i));
      xyz.integer(static_cast<std::int64_t>(i));
      for (const ParticleField& f : fields.subspan(3)) xyz.number(f.value(frame, analysis, i), f.integer);
      xyz.text(radius);
      xyz.end_row();
    }
  });
  xyz.close();
}

}  // namespace

void add_xyz_command(CLI::App& app) {
  auto o = std::make_shared<XyzOptions>();
  CLI::App* cmd = add_trajectory_command(
      app, "xyz", "the selected frames with their per-particle values as extended XYZ (for OVITO)", o->input, o->output,
      "extended XYZ file to write");
  cmd->callback([o] { run_xyz(*o); });
}

}  // namespace granvdw
