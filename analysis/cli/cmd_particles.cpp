// granvdw-analyze particles: one CSV row per particle and selected frame.
#include <cstdint>
#include <memory>
#include <string>

#include "commands.hpp"
#include "io/text_writer.hpp"
#include "options.hpp"
#include "particle_fields.hpp"
#include "trajectory_input.hpp"

namespace granvdw {
namespace {

struct ParticlesOptions {
  InputOptions input;
  std::string output;
};

void run_particles(const ParticlesOptions& o) {
  const TrajectoryInput input(o.input);
  const auto fields = particle_fields();
  io::TextWriter csv(o.output, ',');
  std::string header = "frame,id";
  for (const ParticleField& f : fields) header += std::string(",") + f.name;
  csv.line(header);
  csv.set_columns(2 + fields.size());
  input.analyse([&](std::size_t index, const Frame& frame, const FrameAnalysis& analysis) {
    for (std::size_t i = 0; i < frame.size(); ++i) {
      csv.integer(static_cast<std::int64_t>(index));
      csv.integer(static_cast<std::int64_t>(i));
      for (const ParticleField& f : fields) csv.number(f.value(frame, analysis, i), f.integer);
      csv.end_row();
    }
  });
  csv.close();
}

}  // namespace

void add_particles_command(CLI::App& app) {
  auto o = std::make_shared<ParticlesOptions>();
  CLI::App* cmd = add_trajectory_command(app, "particles",
                                         "per-particle values (Z, q4, q6, w4, w6, q4bar, q6bar, xi, solid, cluster, "
                                         "volume, phi_loc) of the selected frames as CSV",
                                         o->input, o->output, "CSV file to write");
  cmd->callback([o] { run_particles(*o); });
}

}  // namespace granvdw
